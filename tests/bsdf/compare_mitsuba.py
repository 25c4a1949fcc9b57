#!/usr/bin/env python3
"""Compares Aether's BSDF values with Mitsuba 3.9.1's `eval` (scalar_rgb variant).

For every material below, 160 direction pairs are drawn with a fixed seed: half uniform, half
concentrated around the specular (mirror or refracted) direction so that the glossy peak is
exercised. bsdf-eval evaluates Aether's f(wo, wi); Mitsuba's eval includes |cos(wi)|, which is
divided out. Smooth materials are compared on the weights of their Dirac lobes (Mitsuba's
`sample` restricted to one component). A value passes if its relative error is at most 1e-3;
values below 1e-4 are compared with absolute error 1e-7 instead (float rounding of terms such
as exp(-tan^2/alpha^2) far in a lobe's tail dominates there and carries no energy).

usage: compare_mitsuba.py BSDF_EVAL WORKDIR
"""
import os
import subprocess
import sys

try:
    import mitsuba as mi
    import drjit as dr
    import numpy as np
except ImportError as error:  # a missing reference is a failure, never a skip
    print(f"compare_mitsuba: cannot import the reference: {error}", file=sys.stderr)
    sys.exit(1)

PAIRS = 160
REL_TOL = 1e-3
ABS_FLOOR = 1e-4
ABS_TOL = 1e-7

ETA_K = '<rgb name="eta" value="0.200438, 0.924033, 1.10221"/><rgb name="k" value="3.91295, 2.45285, 2.14219"/>'

# name: (XML body of the bsdf, side of wo: "up" or "both", relative IOR for transmissive ones)
MATERIALS = {
    "diffuse": ('type="diffuse"><rgb name="reflectance" value="0.2, 0.5, 0.8"/>', "both", None),
    "twosided_diffuse": ('type="twosided"><bsdf type="diffuse"><rgb name="reflectance" value="0.7, 0.3, 0.1"/></bsdf>', "both", None),
    "twosided_pair": ('type="twosided"><bsdf type="diffuse"/><bsdf type="roughconductor"><float name="alpha" value="0.3"/></bsdf>', "both", None),
    "roughconductor_beckmann": (f'type="roughconductor"><float name="alpha" value="0.3"/>{ETA_K}', "up", None),
    "roughconductor_ggx": (f'type="roughconductor"><string name="distribution" value="ggx"/><float name="alpha" value="0.2"/>{ETA_K}', "up", None),
    "roughconductor_beckmann_aniso": (f'type="roughconductor"><float name="alpha_u" value="0.1"/><float name="alpha_v" value="0.4"/>{ETA_K}<rgb name="specular_reflectance" value="0.9, 0.8, 0.7"/>', "up", None),
    "roughconductor_ggx_aniso": ('type="roughconductor"><string name="distribution" value="ggx"/><float name="alpha_u" value="0.3"/><float name="alpha_v" value="0.05"/>', "up", None),
    "roughdielectric_beckmann": ('type="roughdielectric"><float name="alpha" value="0.2"/><float name="int_ior" value="1.5"/><float name="ext_ior" value="1.0"/>', "both", 1.5),
    "roughdielectric_ggx": ('type="roughdielectric"><string name="distribution" value="ggx"/><float name="alpha" value="0.4"/><float name="int_ior" value="1.33"/><float name="ext_ior" value="1.0"/>', "both", 1.33),
    "roughdielectric_ggx_aniso": ('type="roughdielectric"><string name="distribution" value="ggx"/><float name="alpha_u" value="0.1"/><float name="alpha_v" value="0.3"/><float name="int_ior" value="1.5046"/><float name="ext_ior" value="1.33"/>', "both", 1.5046 / 1.33),
    "roughdielectric_beckmann_aniso": ('type="roughdielectric"><float name="alpha_u" value="0.35"/><float name="alpha_v" value="0.15"/><float name="int_ior" value="1.7"/><float name="ext_ior" value="1.000277"/>', "both", 1.7 / 1.000277),
    "roughplastic_beckmann": ('type="roughplastic"><rgb name="diffuse_reflectance" value="0.3, 0.6, 0.9"/>', "up", None),
    "roughplastic_ggx_nonlinear": ('type="roughplastic"><string name="distribution" value="ggx"/><float name="alpha" value="0.3"/><rgb name="diffuse_reflectance" value="0.8, 0.3, 0.2"/><boolean name="nonlinear" value="true"/>', "up", None),
    "roughplastic_ggx_dense": ('type="roughplastic"><string name="distribution" value="ggx"/><float name="alpha" value="0.05"/><float name="int_ior" value="1.9"/>', "up", None),
    "plastic": ('type="plastic"><rgb name="diffuse_reflectance" value="0.1, 0.5, 0.7"/>', "up", None),
    "plastic_nonlinear": ('type="plastic"><rgb name="diffuse_reflectance" value="0.9, 0.5, 0.2"/><boolean name="nonlinear" value="true"/><float name="int_ior" value="1.6"/>', "up", None),
    "conductor": (f'type="conductor">{ETA_K}', "up", None),
    # Named presets: the loader's tables against Mitsuba's.
    "roughconductor_gold": ('type="roughconductor"><string name="material" value="Au"/><float name="alpha" value="0.2"/>', "up", None),
    "roughdielectric_named": ('type="roughdielectric"><string name="int_ior" value="bk7"/><string name="ext_ior" value="water"/><float name="alpha" value="0.25"/>', "both", 1.5046 / 1.333),
    "plastic_named": ('type="plastic"><string name="int_ior" value="polypropylene"/>', "up", None),
    "dielectric": ('type="dielectric"><float name="int_ior" value="1.5"/><float name="ext_ior" value="1.0"/>', "both", 1.5),
}
SMOOTH = {"plastic", "plastic_nonlinear", "plastic_named", "conductor", "dielectric"}


def unit(v):
    return v / np.linalg.norm(v, axis=-1, keepdims=True)


def draw_pairs(rng, side, eta):
    """Direction pairs (wo, wi) avoiding grazing angles (|cos| >= 0.05)."""
    pairs = []
    while len(pairs) < PAIRS:
        wo = unit(rng.normal(size=3))
        if abs(wo[2]) < 0.05 or (side == "up" and wo[2] < 0):
            continue
        if len(pairs) % 2 == 0:
            wi = unit(rng.normal(size=3))
            if side == "up":
                wi[2] = abs(wi[2])
        else:
            target = np.array([-wo[0], -wo[1], wo[2]])
            if eta is not None and len(pairs) % 4 == 1:
                # Around the refracted direction, from whichever side wo lies on.
                e = eta if wo[2] > 0 else 1 / eta
                sin2 = (1 - wo[2] ** 2) / e**2
                if sin2 < 1:
                    target = np.array([-wo[0] / e, -wo[1] / e, -np.sign(wo[2]) * np.sqrt(1 - sin2)])
            wi = unit(target + 0.25 * rng.normal(size=3))
        if abs(wi[2]) < 0.05:
            continue
        pairs.append((wo, wi))
    return pairs


def mitsuba_eval(bsdf, wo, wi):
    si = dr.zeros(mi.SurfaceInteraction3f)
    si.sh_frame = mi.Frame3f(mi.Vector3f(0, 0, 1))
    si.wi = mi.Vector3f(*wo)
    value = bsdf.eval(mi.BSDFContext(), si, mi.Vector3f(*wi))
    return np.array([value[0], value[1], value[2]]) / abs(wi[2])


def mitsuba_dirac(bsdf, wo, component):
    si = dr.zeros(mi.SurfaceInteraction3f)
    si.sh_frame = mi.Frame3f(mi.Vector3f(0, 0, 1))
    si.wi = mi.Vector3f(*wo)
    ctx = mi.BSDFContext()
    ctx.component = component
    _, weight = bsdf.sample(ctx, si, 0.5, mi.Point2f(0.5, 0.5))
    return np.array([weight[0], weight[1], weight[2]])


def main():
    bsdf_eval, workdir = sys.argv[1], sys.argv[2]
    os.makedirs(workdir, exist_ok=True)
    mi.set_variant("scalar_rgb")
    rng = np.random.default_rng(20240917)

    scene = ['<scene version="3.0.0">']
    queries, expected, owners = [], [], []
    for name, (body, side, eta) in MATERIALS.items():
        scene.append(f'<bsdf id="{name}" {body}</bsdf>')
        bsdf = mi.load_string(f'<bsdf version="3.0.0" {body}</bsdf>')
        for wo, wi in draw_pairs(rng, side, eta):
            if name in SMOOTH:
                kinds = [("specr", 0)] + ([("spect", 1)] if eta is not None else [])
                for kind, component in kinds:
                    queries.append(f"{name} {kind} {wo[0]:.9g} {wo[1]:.9g} {wo[2]:.9g}")
                    expected.append(mitsuba_dirac(bsdf, wo, component))
                    owners.append(name)
            queries.append(f"{name} eval {wo[0]:.9g} {wo[1]:.9g} {wo[2]:.9g} "
                           f"{wi[0]:.9g} {wi[1]:.9g} {wi[2]:.9g}")
            expected.append(mitsuba_eval(bsdf, wo.astype(np.float32), wi.astype(np.float32)))
            owners.append(name)
    scene.append("</scene>")

    scene_file = os.path.join(workdir, "bsdfs.xml")
    query_file = os.path.join(workdir, "queries.txt")
    out_file = os.path.join(workdir, "aether.txt")
    with open(scene_file, "w") as f:
        f.write("\n".join(scene) + "\n")
    with open(query_file, "w") as f:
        f.write("\n".join(queries) + "\n")
    subprocess.run([bsdf_eval, scene_file, query_file, out_file], check=True)
    got = np.loadtxt(out_file, ndmin=2)
    want = np.array(expected)
    if got.shape != want.shape:
        print(f"compare_mitsuba: {got.shape[0]} results for {want.shape[0]} queries")
        return 1

    failed = False
    for name in MATERIALS:
        rows = [i for i, o in enumerate(owners) if o == name]
        worst, worst_row, bad = 0.0, rows[0], 0
        for i in rows:
            for c in range(3):
                a, b = got[i, c], want[i, c]
                if abs(b) < ABS_FLOOR:
                    ok = abs(a - b) <= ABS_TOL
                    err = abs(a - b) / ABS_FLOOR
                else:
                    err = abs(a - b) / abs(b)
                    ok = err <= REL_TOL
                if not np.isfinite(a):
                    ok, err = False, np.inf
                bad += not ok
                if err > worst:
                    worst, worst_row = err, i
        nonzero = sum(1 for i in rows if np.any(want[i] != 0))
        status = "ok" if bad == 0 else "FAIL"
        print(f"{status:4} {name:34} {len(rows):4} queries ({nonzero} nonzero), "
              f"worst relative error {worst:.2e}")
        if bad:
            failed = True
            print(f"     worst: {queries[worst_row]}\n     aether {got[worst_row]} "
                  f"mitsuba {want[worst_row]}")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
