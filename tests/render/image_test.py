"""image_test.py AETHC INTEGRATOR.aeth SCENE.xml MODE [options]

Renders SCENE with `aethc render` in BATCHES independently seeded batches (their spread gives
each pixel's standard error) and checks the mean image. MODE is one of:

  --reference NAME   against tests/render/references/NAME.exr and NAME-stderr.exr (Mitsuba 3):
                     at least 99 % of pixel-channels within 3 sigma (sigma combining both
                     standard errors), relMSE at most --relmse, no NaN or Inf; and the first
                     batch is the same bit for bit with 1 and 2 threads.
  --furnace          every pixel's exact value is 1: the image mean is 1 within 0.5 %.
  --against OTHER    another integrator on the same scene and settings: the same z-test.

Thresholds. The z-test: for a correct renderer z = (a - b) / sigma is close to standard normal,
so 0.27 % of pixel-channels lie beyond 3 sigma. Sigma itself is estimated (from 32 batches here,
16 in the references), which makes z's tails Student-t like: an unbiased render of the Cornell
box has 0.6-0.7 % beyond 3 sigma with 32 batches (1.2 % with 8, which is why 8 are too few).
99 % leaves that room, while a bias of a few percent over a region fails it. relMSE =
mean((a - b)^2 / (b^2 + 0.01)), the usual definition; 0.01 at 256 spp is what an unbiased
path tracer reaches on these scenes with room (the Cornell box gives about 0.002). The furnace
scene's radiance is exactly 1; at 32 x 32 pixels and 64 spp the mean's standard error is below
0.1 %, so 0.5 % fails any bias larger than that.
"""
import argparse
import os
import subprocess
import sys
import tempfile

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))


def read_exr(path):
    import mitsuba as mi
    mi.set_variant("scalar_rgb")
    return np.array(mi.Bitmap(path), dtype=np.float64)[:, :, :3]


def render(args, integrator, out, seed, spp, threads=None):
    cmd = [args.aethc, "render", integrator, "--scene", args.scene, "-o", out,
           "--spp", str(spp), "--seed", str(seed)]
    if args.max_depth is not None:
        cmd += ["--max-depth", str(args.max_depth)]
    if args.resolution:
        cmd += ["--resolution", args.resolution]
    if threads:
        cmd += ["--threads", str(threads)]
    result = subprocess.run(cmd, capture_output=True, text=True)
    if result.returncode != 0:
        sys.exit("aethc render failed (%d):\n%s%s" % (result.returncode, result.stdout,
                                                     result.stderr))
    return read_exr(out)


def batches(args, integrator, tmp):
    images = np.stack([render(args, integrator, os.path.join(tmp, "b%d.exr" % seed),
                              1000 + seed, args.spp // args.batches)
                       for seed in range(args.batches)])
    mean = images.mean(axis=0)
    stderr = images.std(axis=0, ddof=1) / np.sqrt(args.batches)
    return mean, stderr


def z_test(name, a, sa, b, sb, keep=None):
    # A pixel that every sample sees the same (an emitter's interior) has a standard error of
    # a few float roundings of its mean; 1e-4 of the value bounds those.
    floor = 1e-4 * np.maximum(np.abs(a), np.abs(b))
    sigma = np.sqrt(sa * sa + sb * sb + floor * floor)
    if keep:
        import mitsuba as mi
        os.makedirs(keep, exist_ok=True)
        z = np.where(sigma > 0, (a - b) / np.where(sigma > 0, sigma, 1), 0)
        for file, data in (("render", a), ("render-stderr", sa), ("z", z)):
            mi.Bitmap(data.astype(np.float32)).write(os.path.join(keep, file + ".exr"))
    diff = np.abs(a - b)
    # A pixel-channel with no spread in either image (both black, say) passes when equal.
    within = np.where(sigma > 0, diff <= 3 * sigma, diff <= 1e-6 * np.maximum(1, np.abs(b)))
    fraction = within.mean()
    print("%s: %.2f %% of pixel-channels within 3 sigma (needed: 99 %%)" % (name, 100 * fraction))
    return fraction >= 0.99


def main(argv):
    parser = argparse.ArgumentParser()
    parser.add_argument("aethc")
    parser.add_argument("integrator")
    parser.add_argument("scene")
    mode = parser.add_mutually_exclusive_group(required=True)
    mode.add_argument("--reference")
    mode.add_argument("--furnace", action="store_true")
    mode.add_argument("--against")
    parser.add_argument("--spp", type=int, default=256)
    parser.add_argument("--batches", type=int, default=32)
    parser.add_argument("--max-depth", type=int)
    parser.add_argument("--resolution")
    parser.add_argument("--relmse", type=float, default=0.01)
    parser.add_argument("--keep", help="write the mean, its standard error and z to this directory")
    args = parser.parse_args(argv)

    ok = True
    with tempfile.TemporaryDirectory() as tmp:
        mean, stderr = batches(args, args.integrator, tmp)
        if not np.isfinite(mean).all():
            print("the image has NaN or Inf pixels")
            ok = False
        if args.furnace:
            m = mean.mean()
            print("furnace: mean %.5f (needed: 1 +- 0.005)" % m)
            ok = ok and abs(m - 1) <= 0.005
        elif args.against:
            other, other_stderr = batches(args, args.against, tmp)
            ok = z_test("against %s" % os.path.basename(args.against), mean, stderr, other,
                        other_stderr, args.keep) and ok
        else:
            # A name is one of references/; a path names files elsewhere (PATH.exr, PATH-stderr.exr).
            base = (args.reference if os.sep in args.reference
                    else os.path.join(HERE, "references", args.reference))
            ref, ref_stderr = read_exr(base + ".exr"), read_exr(base + "-stderr.exr")
            if ref.shape != mean.shape:
                sys.exit("the reference is %s, the render %s" % (ref.shape, mean.shape))
            ok = z_test(args.reference, mean, stderr, ref, ref_stderr, args.keep) and ok
            relmse = np.mean((mean - ref) ** 2 / (ref * ref + 0.01))
            print("relMSE %.5f at %d spp (needed: at most %g)" % (relmse, args.spp, args.relmse))
            ok = ok and relmse <= args.relmse
            one = render(args, args.integrator, os.path.join(tmp, "t1.exr"), 1000,
                         args.spp // args.batches, threads=1)
            two = render(args, args.integrator, os.path.join(tmp, "t2.exr"), 1000,
                         args.spp // args.batches, threads=2)
            same = np.array_equal(one, two)
            print("1 and 2 threads: %s" % ("the same image" if same else "different images"))
            ok = ok and same
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
