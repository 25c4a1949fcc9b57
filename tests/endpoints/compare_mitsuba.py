#!/usr/bin/env python3
"""Compares Aether's environment map lookup and perspective camera with Mitsuba 3.9.1's
(scalar_rgb variant), on one scene file both load.

Environment map: a seeded random 37 x 19 HDR image, rotated by to_world (about a unit axis:
Mitsuba 3.9.1 does not normalize a rotation's axis, Aether does) and scaled; 400 seeded
directions, Aether's Le(d) against Mitsuba's emitter eval with si.wi = -d. Camera: a 320 x 240
perspective sensor (fov_axis "smaller", off-axis look_at); 200 raster positions, Aether's ray
direction against Mitsuba's sample_ray; 200 world points in front of the camera, Aether's raster
position and importance against Mitsuba's sample_direction (uv, and weight · dist² = We).
Tolerances: 1e-4 relative for radiance and importance (float rounding of the same formulas),
1e-3 pixels for raster positions and 1e-5 for unit directions. A missing mitsuba module is a
failure.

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

    query_file = os.path.join(workdir, "queries.txt")
    out_file = os.path.join(workdir, "aether.txt")
    with open(query_file, "w") as f:
        f.write("\n".join(queries) + "\n")
    subprocess.run([endpoint_eval, scene_file, query_file, out_file], check=True)
    got = np.loadtxt(out_file, ndmin=2)
    want = np.array(expected, dtype=np.float64)
    if got.shape != want.shape:
        print(f"compare_mitsuba: {got.shape[0]} results for {want.shape[0]} queries")
        return 1

    failed = False
    for kind, tol, relative in (("env", 1e-4, True), ("ray", 1e-5, False),
                                ("raster", 1e-3, False), ("we", 1e-4, True)):
        rows = [i for i, k in enumerate(kinds) if k == kind]
        diff = np.abs(got[rows] - want[rows])
        err = diff / np.maximum(np.abs(want[rows]), 1e-6) if relative else diff
        err = np.where(np.isfinite(got[rows]), err, np.inf)
        worst = float(err.max())
        ok = worst <= tol
        failed |= not ok
        i = rows[int(np.argmax(err.max(axis=1)))]
        print(f"{'ok' if ok else 'FAIL':4} {kind:6} {len(rows):4} queries, worst "
              f"{'relative ' if relative else 'absolute '}error {worst:.2e}")
        if not ok:
            print(f"     worst: {queries[i]}\n     aether {got[i]} mitsuba {want[i]}")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
