"""image_test.py AETHC INTEGRATOR.aeth SCENE.xml MODE [options]

Renders SCENE with `aethc render` (each pixel's standard error from the spread of its samples,
`--stderr-image`) and checks the image. MODE is one of:

  --reference NAME   against tests/render/references/NAME.exr and NAME-stderr.exr (Mitsuba 3):
                     at least 99 % of pixel-channels within 3 sigma (sigma combining both
                     standard errors) at --spp, relMSE at most --relmse at --relmse-spp, no
                     NaN or Inf; and the image is the same bit for bit with 1 and 2 threads.
  --furnace VALUE    every pixel's exact value is VALUE: the image mean is VALUE within 0.5 %.
  --against OTHER    another integrator on the same scene and settings: the same z-test
                     (--max-depth is given to INTEGRATOR only).

Thresholds. The z-test: for a correct renderer z = (a - b) / sigma is close to standard normal,
so 0.27 % of pixel-channels lie beyond 3 sigma. Sigma itself is estimated (from 256 samples per
pixel here, from 16 batches in the references), and path tracing's distributions are skewed
(rare bright paths), which fattens z's tails; 99 % leaves room for that, while a bias of a few
percent over a region fails it. The skew matters at low sample counts: on the Veach scene, light
reflected by the near-mirror plates onto the walls arrives through rare paths, and at 256 spp
1.4 % of pixel-channels lay beyond 3 sigma, nearly all on the low side (the sample mean of a
right-skewed distribution is usually below its expectation, and its spread underestimated),
against 0.6 % at 1024 spp; hence the z-test's 1024 spp, and relMSE at 256 spp as asked. relMSE =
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


def render(args, integrator, out, seed, spp, threads=None, stderr_out=None, depth=True):
    cmd = [args.aethc, "render", integrator, "--scene", args.scene, "-o", out,
           "--spp", str(spp), "--seed", str(seed)]
    if stderr_out:
        cmd += ["--stderr-image", stderr_out]
    if args.max_depth is not None and depth:
        cmd += ["--max-depth", str(args.max_depth)]
    if args.resolution:
        cmd += ["--resolution", args.resolution]
    if threads:
        cmd += ["--threads", str(threads)]
    if args.fast_traversal:
        cmd += ["--fast-traversal"]
    result = subprocess.run(cmd, capture_output=True, text=True)
    if result.returncode != 0:
        sys.exit("aethc render failed (%d):\n%s%s" % (result.returncode, result.stdout,
                                                     result.stderr))
    return read_exr(out)


def render_with_error(args, integrator, tmp, depth=True):
    name = os.path.basename(integrator)
    mean = render(args, integrator, os.path.join(tmp, name + ".exr"), 1000, args.spp,
                  stderr_out=os.path.join(tmp, name + "-stderr.exr"), depth=depth)
    return mean, read_exr(os.path.join(tmp, name + "-stderr.exr"))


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
    mode.add_argument("--furnace", type=float)
    mode.add_argument("--against")
    parser.add_argument("--spp", type=int, default=1024)
    parser.add_argument("--relmse-spp", type=int, default=256)
    parser.add_argument("--max-depth", type=int)
    parser.add_argument("--resolution")
    parser.add_argument("--relmse", type=float, default=0.01)
    parser.add_argument("--fast-traversal", action="store_true",
                        help="render with aethc render --fast-traversal")
    parser.add_argument("--keep", help="write the mean, its standard error and z to this directory")
    args = parser.parse_args(argv)

    ok = True
    with tempfile.TemporaryDirectory() as tmp:
        mean, stderr = render_with_error(args, args.integrator, tmp)
        if not np.isfinite(mean).all():
            print("the image has NaN or Inf pixels")
            ok = False
        if args.furnace is not None:
            m = mean.mean()
            print("furnace: mean %.5f (needed: %g within 0.5 %%)" % (m, args.furnace))
            ok = ok and abs(m - args.furnace) <= 0.005 * args.furnace
        elif args.against:
            other, other_stderr = render_with_error(args, args.against, tmp, depth=False)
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
            low = render(args, args.integrator, os.path.join(tmp, "relmse.exr"), 2000,
                         args.relmse_spp)
            relmse = np.mean((low - ref) ** 2 / (ref * ref + 0.01))
            print("relMSE %.5f at %d spp (needed: at most %g)" % (relmse, args.relmse_spp,
                                                                  args.relmse))
            if not np.isfinite(low).all():
                print("the %d spp image has NaN or Inf pixels" % args.relmse_spp)
                ok = False
            ok = ok and relmse <= args.relmse
            one = render(args, args.integrator, os.path.join(tmp, "t1.exr"), 7, 16, threads=1)
            two = render(args, args.integrator, os.path.join(tmp, "t2.exr"), 7, 16, threads=2)
            same = np.array_equal(one, two)
            print("1 and 2 threads: %s" % ("the same image" if same else "different images"))
            ok = ok and same
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
