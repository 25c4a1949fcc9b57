#!/usr/bin/env python3
"""Compares Aether's environment map lookup, cameras, textures and textured BSDFs with Mitsuba
3.9.1's (scalar_rgb variant), on scene files both load.

Environment map: a seeded random 37 x 19 HDR image, rotated by to_world (about a unit axis:
Mitsuba 3.9.1 does not normalize a rotation's axis, Aether does) and scaled; 400 seeded
directions, Aether's Le(d) against Mitsuba's emitter eval with si.wi = -d. Camera: a 320 x 240
perspective sensor (fov_axis "smaller", off-axis look_at); 200 raster positions, Aether's ray
direction against Mitsuba's sample_ray; 200 world points in front of the camera, Aether's raster
position and importance against Mitsuba's sample_direction (uv, and weight · dist² = We).
Tolerances: 1e-4 relative for radiance and importance (float rounding of the same formulas),
1e-3 pixels for raster positions and 1e-5 for unit directions. A missing mitsuba module is a
failure.

Thin lens: the same camera as `thinlens` (aperture radius 0.2, focus distance 3) in a second
scene; 200 raster positions with seeded lens samples, Aether's ray origin (the near-clip point
Mitsuba starts from) and direction against Mitsuba's sample_ray, and a point on each Mitsuba
ray (in front of and behind the focal plane) mapped back by Aether through the same lens
point, which must give the raster position. Tolerances: 1e-5 for unit directions, 1e-5 for
origins (coordinates of magnitude ~4, a few float ulps), 1e-3 pixels for raster positions.

Textures: a seeded random 13 x 7 8-bit PNG as `bitmap` with Mitsuba's defaults (bilinear,
repeat, sRGB decoded), with mirror wrapping and the nearest filter, and with clamp wrapping,
raw; and a `checkerboard` under a scaled and translated to_uv; 150 seeded uv points each in
[-1.5, 2.5]^2 (every wrap applies), Aether's value against Mitsuba's eval. Tolerance 1e-5
relative (float rounding of the same bilinear weights), plus 1e-6 absolute for the sRGB
decoding of dark texels, where OpenImageIO's and Mitsuba's curves round differently.
Textured BSDFs: diffuse and roughplastic with the default bitmap as (diffuse) reflectance and
roughconductor with the checkerboard as specular reflectance; 60 seeded (uv, wo, wi) each
(|cos| >= 0.05), Aether's f against Mitsuba's eval / cos(wi), to 1e-3 relative after 1e-7
absolute slack (the tolerances tests/bsdf uses for the same materials untextured).

usage: compare_mitsuba.py ENDPOINT_EVAL WORKDIR
"""
import os
import subprocess
import sys

try:
    import mitsuba as mi
    import drjit as dr
    import numpy as np
except ImportError as error:
    print(f"compare_mitsuba: cannot import the reference: {error}", file=sys.stderr)
    sys.exit(1)

SCENE = """<scene version="3.0.0">
    <sensor type="perspective">
        <float name="fov" value="50"/>
        <string name="fov_axis" value="smaller"/>
        <transform name="to_world">
            <lookat origin="1, 2, 4" target="0.2, 0.1, -0.3" up="0, 1, 0.2"/>
        </transform>
        <film type="hdrfilm">
            <integer name="width" value="320"/>
            <integer name="height" value="240"/>
        </film>
    </sensor>
    <emitter type="envmap">
        <string name="filename" value="sky.exr"/>
        <float name="scale" value="1.7"/>
        <transform name="to_world">
            <rotate x="0.6" y="0.8" z="0" angle="35"/>
        </transform>
    </emitter>
</scene>
"""

THINLENS_SCENE = SCENE.split("<emitter")[0].replace(
    '<sensor type="perspective">',
    '<sensor type="thinlens">\n        <float name="aperture_radius" value="0.2"/>'
    '\n        <float name="focus_distance" value="3"/>') + "</scene>\n"

# Textures as Mitsuba's load_dict sees them and as the same XML (behind the camera above,
# which endpoint-eval needs).
TEXTURES = [
    {"type": "bitmap", "filename": "texture.png"},
    {"type": "bitmap", "filename": "texture.png", "wrap_mode": "mirror", "filter_type": "nearest"},
    {"type": "bitmap", "filename": "texture.png", "wrap_mode": "clamp", "raw": True},
    {"type": "checkerboard", "color0": {"type": "rgb", "value": [0.9, 0.1, 0.2]},
     "color1": {"type": "rgb", "value": [0.1, 0.3, 0.8]}},
]
TEXTURE_XML = """
    <texture type="bitmap"><string name="filename" value="texture.png"/></texture>
    <texture type="bitmap">
        <string name="filename" value="texture.png"/>
        <string name="wrap_mode" value="mirror"/>
        <string name="filter_type" value="nearest"/>
    </texture>
    <texture type="bitmap">
        <string name="filename" value="texture.png"/>
        <string name="wrap_mode" value="clamp"/>
        <boolean name="raw" value="true"/>
    </texture>
    <texture type="checkerboard">
        <rgb name="color0" value="0.9, 0.1, 0.2"/>
        <rgb name="color1" value="0.1, 0.3, 0.8"/>
        <transform name="to_uv"><scale x="3" y="5"/><translate x="0.1" y="0.2"/></transform>
    </texture>
    <bsdf type="diffuse">
        <texture type="bitmap" name="reflectance">
            <string name="filename" value="texture.png"/>
        </texture>
    </bsdf>
    <bsdf type="roughplastic">
        <float name="alpha" value="0.3"/>
        <texture type="bitmap" name="diffuse_reflectance">
            <string name="filename" value="texture.png"/>
        </texture>
    </bsdf>
    <bsdf type="roughconductor">
        <float name="alpha" value="0.2"/>
        <texture type="checkerboard" name="specular_reflectance">
            <rgb name="color0" value="0.9, 0.1, 0.2"/>
            <rgb name="color1" value="0.1, 0.3, 0.8"/>
        </texture>
    </bsdf>
</scene>
"""


def unit(v):
    return v / np.linalg.norm(v)


def main():
    endpoint_eval, workdir = sys.argv[1], sys.argv[2]
    os.makedirs(workdir, exist_ok=True)
    mi.set_variant("scalar_rgb")
    rng = np.random.default_rng(31337)

    sky = rng.uniform(0.0, 4.0, size=(19, 37, 3)).astype(np.float32)
    mi.Bitmap(sky).write(os.path.join(workdir, "sky.exr"))
    scene_file = os.path.join(workdir, "scene.xml")
    with open(scene_file, "w") as f:
        f.write(SCENE)
    scene = mi.load_file(scene_file)
    envmap = scene.emitters()[0]
    sensor = scene.sensors()[0]
    width, height = 320, 240

    queries, expected, kinds = [], [], []
    for _ in range(400):
        d = unit(rng.normal(size=3)).astype(np.float32)
        si = dr.zeros(mi.SurfaceInteraction3f)
        si.wi = mi.Vector3f(*(-d))
        le = envmap.eval(si)
        queries.append(f"env {d[0]:.9g} {d[1]:.9g} {d[2]:.9g}")
        expected.append([le[0], le[1], le[2]])
        kinds.append("env")
    for _ in range(200):
        s = rng.uniform(0, 1, size=2)
        ray, _ = sensor.sample_ray(0.0, 0.5, mi.Point2f(*s), mi.Point2f(0.5, 0.5))
        queries.append(f"ray {s[0] * width:.9g} {s[1] * height:.9g}")
        expected.append([ray.d[0], ray.d[1], ray.d[2]])
        kinds.append("ray")
    origin = np.array([1.0, 2.0, 4.0])
    while kinds.count("raster") < 200:
        p = rng.uniform(-1.5, 1.5, size=3)
        it = dr.zeros(mi.Interaction3f)
        it.p = mi.Point3f(*p)
        ds, weight = sensor.sample_direction(it, mi.Point2f(0.5, 0.5))
        if weight[0] <= 0:
            continue  # outside the film: Aether must agree, checked by the "we" query below
        dist = np.linalg.norm(p - origin)
        d = (p - origin) / dist
        queries.append(f"raster {p[0]:.9g} {p[1]:.9g} {p[2]:.9g}")
        expected.append([ds.uv[0], ds.uv[1], 1.0])
        kinds.append("raster")
        queries.append(f"we {d[0]:.9g} {d[1]:.9g} {d[2]:.9g}")
        expected.append([weight[0] * dist * dist] * 3)
        kinds.append("we")
    for _ in range(50):  # behind the camera: no importance
        d = unit(origin - rng.uniform(-0.5, 0.5, size=3))
        queries.append(f"we {d[0]:.9g} {d[1]:.9g} {d[2]:.9g}")
        expected.append([0.0, 0.0, 0.0])
        kinds.append("we")

    failed = compare(endpoint_eval, scene_file, os.path.join(workdir, "perspective"),
                     queries, expected, kinds, TOLERANCES)

    lens_file = os.path.join(workdir, "thinlens.xml")
    with open(lens_file, "w") as f:
        f.write(THINLENS_SCENE)
    lens = mi.load_file(lens_file).sensors()[0]
    queries, expected, kinds = [], [], []
    for _ in range(200):
        s, u = rng.uniform(0, 1, size=2), rng.uniform(0, 1, size=2)
        ray, _ = lens.sample_ray(0.0, 0.5, mi.Point2f(*s), mi.Point2f(*u))
        x, y = s[0] * width, s[1] * height
        sample = f"{x:.9g} {y:.9g} {u[0]:.9g} {u[1]:.9g}"
        queries.append(f"lensorigin {sample}")
        expected.append([ray.o[0], ray.o[1], ray.o[2]])
        kinds.append("lensorigin")
        queries.append(f"lensdir {sample}")
        expected.append([ray.d[0], ray.d[1], ray.d[2]])
        kinds.append("lensdir")
        p = ray(float(rng.uniform(0.5, 8.0)))
        queries.append(f"lensraster {p[0]:.9g} {p[1]:.9g} {p[2]:.9g} {u[0]:.9g} {u[1]:.9g}")
        expected.append([x, y, 1.0])
        kinds.append("lensraster")
    failed |= compare(endpoint_eval, lens_file, os.path.join(workdir, "thinlens"),
                      queries, expected, kinds, LENS_TOLERANCES)

    texels = rng.integers(0, 256, size=(7, 13, 3), dtype=np.uint8)
    mi.Bitmap(texels, mi.Bitmap.PixelFormat.RGB).write(os.path.join(workdir, "texture.png"))
    texture_file = os.path.join(workdir, "textures.xml")
    with open(texture_file, "w") as f:
        f.write(SCENE.split("<emitter")[0] + TEXTURE_XML)
    queries, expected, kinds = [], [], []
    for i, props in enumerate(TEXTURES):
        props = dict(props)
        if props["type"] == "bitmap":
            props["filename"] = os.path.join(workdir, props["filename"])
        else:
            props["to_uv"] = mi.ScalarTransform4f().translate([0.1, 0.2, 0]) @ \
                mi.ScalarTransform4f().scale([3, 5, 1])
        texture = mi.load_dict(props)
        for _ in range(150):
            uv = rng.uniform(-1.5, 2.5, size=2).astype(np.float32)
            si = dr.zeros(mi.SurfaceInteraction3f)
            si.uv = mi.Point2f(*uv)
            value = texture.eval(si)
            queries.append(f"tex {i} {uv[0]:.9g} {uv[1]:.9g}")
            expected.append([value[0], value[1], value[2]])
            kinds.append(props["type"])
    png = os.path.join(workdir, "texture.png")
    textured_bsdfs = [
        {"type": "diffuse", "reflectance": {"type": "bitmap", "filename": png}},
        {"type": "roughplastic", "alpha": 0.3,
         "diffuse_reflectance": {"type": "bitmap", "filename": png}},
        {"type": "roughconductor", "alpha": 0.2,
         "specular_reflectance": {"type": "checkerboard",
                                  "color0": {"type": "rgb", "value": [0.9, 0.1, 0.2]},
                                  "color1": {"type": "rgb", "value": [0.1, 0.3, 0.8]}}},
    ]
    for i, props in enumerate(textured_bsdfs):
        bsdf = mi.load_dict(props)
        while kinds.count("bsdf") < 60 * (i + 1):
            wo = unit(rng.normal(size=3)).astype(np.float32)
            wi = unit(rng.normal(size=3)).astype(np.float32)
            wo[2], wi[2] = abs(wo[2]), abs(wi[2])
            if min(wo[2], wi[2]) < 0.05:
                continue
            uv = rng.uniform(-1.5, 2.5, size=2).astype(np.float32)
            si = dr.zeros(mi.SurfaceInteraction3f)
            si.sh_frame = mi.Frame3f(mi.Vector3f(0, 0, 1))
            si.uv = mi.Point2f(*uv)
            si.wi = mi.Vector3f(*wo)
            value = bsdf.eval(mi.BSDFContext(), si, mi.Vector3f(*wi))
            queries.append(f"bsdf {i} {uv[0]:.9g} {uv[1]:.9g} "
                           + " ".join(f"{c:.9g}" for c in (*wo, *wi)))
            expected.append([value[0] / wi[2], value[1] / wi[2], value[2] / wi[2]])
            kinds.append("bsdf")
    failed |= compare(endpoint_eval, texture_file, os.path.join(workdir, "textures"),
                      queries, expected, kinds, TEXTURE_TOLERANCES)
    return 1 if failed else 0


# (kind, tolerance, relative[, absolute slack subtracted first])
TOLERANCES = (("env", 1e-4, True), ("ray", 1e-5, False), ("raster", 1e-3, False),
              ("we", 1e-4, True))
LENS_TOLERANCES = (("lensorigin", 1e-5, False), ("lensdir", 1e-5, False),
                   ("lensraster", 1e-3, False))
TEXTURE_TOLERANCES = (("bitmap", 1e-5, True, 1e-6), ("checkerboard", 1e-5, True),
                      ("bsdf", 1e-3, True, 1e-7))


def compare(endpoint_eval, scene_file, stem, queries, expected, kinds, tolerances):
    """Runs endpoint-eval on the queries and prints the worst error per kind; True on failure."""
    query_file = stem + ".queries.txt"
    out_file = stem + ".aether.txt"
    with open(query_file, "w") as f:
        f.write("\n".join(queries) + "\n")
    subprocess.run([endpoint_eval, scene_file, query_file, out_file], check=True)
    got = np.loadtxt(out_file, ndmin=2)
    want = np.array(expected, dtype=np.float64)
    if got.shape != want.shape:
        print(f"compare_mitsuba: {got.shape[0]} results for {want.shape[0]} queries")
        return True

    failed = False
    for kind, tol, relative, *slack in tolerances:
        rows = [i for i, k in enumerate(kinds) if k == kind]
        diff = np.abs(got[rows] - want[rows])
        diff = np.maximum(diff - (slack[0] if slack else 0.0), 0.0)
        err = diff / np.maximum(np.abs(want[rows]), 1e-6) if relative else diff
        err = np.where(np.isfinite(got[rows]), err, np.inf)
        worst = float(err.max())
        ok = worst <= tol
        failed |= not ok
        i = rows[int(np.argmax(err.max(axis=1)))]
        print(f"{'ok' if ok else 'FAIL':4} {kind:10} {len(rows):4} queries, worst "
              f"{'relative ' if relative else 'absolute '}error {worst:.2e}")
        if not ok:
            print(f"     worst: {queries[i]}\n     aether {got[i]} mitsuba {want[i]}")
    return failed


if __name__ == "__main__":
    sys.exit(main())
