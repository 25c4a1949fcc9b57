"""mitsuba_path_tracer.py [options]

Path tracing of one scene by Aether and by Mitsuba 3 (scalar_rgb and llvm_ad_rgb) with the same
scene file, resolution, samples per pixel, max_depth and box filter, at each thread count:
samples/s, and relMSE against a reference at equal spp and at equal time.

Aether is measured through bench_path_tracer (the generated path.aeth and the hand-written
tracer, in one process) and, with --aethc, through `aethc render` as well. Mitsuba runs in a
subprocess per variant and thread count (this script with --worker), which loads the scene
(not timed), renders once (for llvm_ad_rgb this first render includes the JIT compilation,
reported separately, from a cold kernel cache) and then times a second render with another
seed. Everything is repeated --repetitions times, the renderers interleaved within each
repetition (the machine's clock drifts), and medians are reported. Equal time: each renderer
then renders once more with the spp that fits in the time the reference renderer (Aether's
generated tracer) took for --spp, and that image's relMSE is reported.

relMSE = mean((a - b)^2 / (b^2 + 0.01)), as in tests/render/image_test.py; the reference's
own noise adds mean(stderr^2 / (b^2 + 0.01)) to every figure, printed as the floor.
"""
import argparse
import json
import os
import re
import statistics
import subprocess
import sys
import tempfile
import time

import numpy as np

ROOT = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
sys.path.insert(0, os.path.join(ROOT, "tests", "render"))
# The scene with a box filter, as the references are rendered: Aether's render loop filters
# with a box.
from make_references import prepared_scene  # noqa: E402
LIBLLVM = "/usr/lib/llvm-19/lib/libLLVM-19.so"


def relmse(a, b):
    return float(np.mean((a - b) ** 2 / (b * b + 0.01)))


def read_exr(path):
    import mitsuba as mi
    if mi.variant() is None:
        mi.set_variant("scalar_rgb")
    return np.array(mi.Bitmap(path), dtype=np.float64)[:, :, :3]


# --- Mitsuba, in its own process -------------------------------------------------------------

def worker(args):
    """Prints one JSON object: the first and the timed render at args.spp or, with --equal-spp,
    one render at each of those; each with seconds, CPU seconds / wall seconds and relMSE against the reference."""
    import drjit as dr
    import mitsuba as mi
    mi.set_variant(args.variant)
    # Read before the thread count is set: with one thread, mi.Bitmap's EXR loading hangs.
    reference = read_exr(args.reference) if args.reference else None
    dr.set_thread_count(args.threads)
    jit = args.variant.startswith("llvm")
    if jit:
        dr.set_flag(dr.JitFlag.KernelHistory, True)
    width, height = map(int, args.resolution.split("x"))
    path = prepared_scene(args.scene)
    try:
        scene = mi.load_file(path, resx=str(width), resy=str(height), spp=str(args.spp),
                             max_depth=str(args.max_depth))
    finally:
        os.remove(path)

    def render(spp, seed):
        if jit:
            dr.kernel_history_clear()
        wall, cpu = time.perf_counter(), time.process_time()
        image = mi.render(scene, spp=spp, seed=seed)
        dr.eval(image)
        dr.sync_thread()
        wall, cpu = time.perf_counter() - wall, time.process_time() - cpu
        result = dict(spp=spp, seconds=wall, cpu_per_wall=cpu / wall,
                      samples_per_s=width * height * spp / wall)
        if jit:
            kernels = [k for k in dr.kernel_history() if k.get("type") == dr.KernelType.JIT]
            result["jit_ms"] = sum(k.get("codegen_time", 0) + k.get("backend_time", 0)
                                   for k in kernels)
            result["kernel_ms"] = sum(k.get("execution_time", 0) for k in kernels)
            result["disk_cache_hits"] = sum(1 for k in kernels if k.get("cache_disk"))
            result["kernels"] = len(kernels)
        if reference is not None:
            result["relmse"] = relmse(np.array(image, dtype=np.float64)[:, :, :3], reference)
        return result

    out = dict(variant=args.variant, threads=args.threads, equal_time=[])
    if not args.equal_spp:
        out["first"] = render(args.spp, 0)
        out["timed"] = render(args.spp, 1)
    for spp in args.equal_spp or []:
        if jit:
            render(spp, 2)  # the first render of a sample count compiles its kernel: untimed
        out["equal_time"].append(render(spp, 3))
    print(json.dumps(out))


def run_mitsuba(args, variant, threads, spp, equal_spp=()):
    cmd = [sys.executable, os.path.abspath(__file__), "--worker", "--variant", variant,
           "--threads", str(threads), "--spp", str(spp), "--scene", args.scene,
           "--resolution", args.resolution, "--max-depth", str(args.max_depth)]
    if args.reference:
        cmd += ["--reference", args.reference]
    for s in equal_spp:
        cmd += ["--equal-spp", str(s)]
    env = dict(os.environ)
    if variant.startswith("llvm"):
        if "DRJIT_LIBLLVM_PATH" not in env and os.path.exists(LIBLLVM):
            env["DRJIT_LIBLLVM_PATH"] = LIBLLVM
    with tempfile.TemporaryDirectory() as home:
        # Dr.Jit caches kernels under $HOME/.drjit: a fresh home makes the first render's JIT
        # time that of a cold cache, every run.
        env["HOME"] = home
        result = subprocess.run(cmd, capture_output=True, text=True, env=env)
    if result.returncode != 0:
        sys.exit("mitsuba %s failed (%d):\n%s%s" % (variant, result.returncode, result.stdout,
                                                    result.stderr))
    return json.loads(result.stdout.strip().splitlines()[-1])


# --- Aether -----------------------------------------------------------------------------------

def run_bench(args, threads, spp, integrators, out_dir):
    """bench_path_tracer: {integrator: (seconds, samples/s, image)}."""
    cmd = [args.bench, "--scene", args.scene, "--resolution", args.resolution, "--spp", str(spp),
           "--max-depth", str(args.max_depth), "--threads", str(threads), "--repetitions", "1",
           "--integrators", ",".join(integrators), "--write", out_dir]
    if args.fast_traversal:
        cmd.append("--fast-traversal")
    result = subprocess.run(cmd, capture_output=True, text=True)
    if result.returncode != 0:
        sys.exit("%s failed (%d):\n%s%s" % (args.bench, result.returncode, result.stdout,
                                            result.stderr))
    runs = {}
    for m in re.finditer(r"^result (\S+) threads \d+ samples_per_s (\S+) seconds (\S+) "
                         r"samples_per_cpu_s (\S+)$", result.stdout, re.M):
        name = m.group(1)
        image = read_exr(os.path.join(out_dir, "%s-%dt.exr" % (name, threads)))
        runs[name] = dict(seconds=float(m.group(3)), samples_per_s=float(m.group(2)),
                          samples_per_cpu_s=float(m.group(4)), image=image)
    return runs


def run_aethc(args, threads, spp, out_dir):
    """`aethc render`: seconds and samples/s from its summary line, and the image."""
    out = os.path.join(out_dir, "aethc-%dt.exr" % threads)
    cmd = [args.aethc, "render", args.integrator, "--scene", args.scene, "--spp", str(spp),
           "--max-depth", str(args.max_depth), "--threads", str(threads),
           "--resolution", args.resolution, "-o", out]
    if args.fast_traversal:
        cmd.append("--fast-traversal")
    result = subprocess.run(cmd, capture_output=True, text=True)
    if result.returncode != 0:
        sys.exit("aethc render failed (%d):\n%s%s" % (result.returncode, result.stdout,
                                                     result.stderr))
    m = re.search(r"in ([0-9.]+) s \([0-9.]+ M samples/s", result.stdout + result.stderr)
    if not m:
        sys.exit("no summary line in the output of aethc render:\n" + result.stdout
                 + result.stderr)
    # The rate from the time, which has more digits than the printed rate.
    width, height = map(int, args.resolution.split("x"))
    seconds = float(m.group(1))
    return dict(seconds=seconds, samples_per_s=width * height * spp / seconds,
                image=read_exr(out))


# --- The comparison ---------------------------------------------------------------------------

def main(args):
    reference = read_exr(args.reference) if args.reference else None
    floor = None
    if args.reference:
        stderr_path = args.reference.replace(".exr", "-stderr.exr")
        if os.path.exists(stderr_path):
            s = read_exr(stderr_path)
            floor = float(np.mean(s * s / (reference * reference + 0.01)))
    aether = ["generated", "hand-written"] if args.bench else []
    if args.aethc:
        aether.append("aethc render")
    baseline = "aethc render" if args.aethc else "generated"
    names = aether + list(args.variants)
    print("%s, %s, %d spp, max depth %d, box filter, %d repetitions"
          % (os.path.relpath(args.scene, ROOT), args.resolution, args.spp, args.max_depth,
             args.repetitions))
    if floor is not None:
        print("reference %s: its own noise adds %.5f to every relMSE"
              % (os.path.relpath(args.reference, ROOT), floor))

    with tempfile.TemporaryDirectory() as tmp:
        for threads in args.threads:
            runs = {name: [] for name in names}
            jit = {}
            for rep in range(args.repetitions):
                if args.bench:
                    for name, run in run_bench(args, threads, args.spp,
                                               ["generated", "hand-written"], tmp).items():
                        runs[name].append(run)
                if args.aethc:
                    runs["aethc render"].append(run_aethc(args, threads, args.spp, tmp))
                for variant in args.variants:
                    r = run_mitsuba(args, variant, threads, args.spp)
                    timed = r["timed"]
                    runs[variant].append(dict(seconds=timed["seconds"],
                                              samples_per_s=timed["samples_per_s"],
                                              samples_per_cpu_s=timed["samples_per_s"]
                                              / timed["cpu_per_wall"],
                                              relmse=r["timed"].get("relmse"),
                                              cpu_per_wall=r["timed"]["cpu_per_wall"]))
                    if "jit_ms" in r["first"]:
                        jit.setdefault(variant, []).append(r["first"])
                print("threads %d, repetition %d: %s" % (threads, rep + 1, ", ".join(
                    "%s %.3f s" % (n, runs[n][-1]["seconds"]) for n in names)), flush=True)

            med = {n: statistics.median(r["samples_per_s"] for r in runs[n]) for n in names}
            cpu = {n: statistics.median(r["samples_per_cpu_s"] for r in runs[n])
                   if all("samples_per_cpu_s" in r for r in runs[n]) else None for n in names}
            seconds = {n: statistics.median(r["seconds"] for r in runs[n]) for n in names}
            target = seconds[baseline]
            table = []
            for n in names:
                last = runs[n][-1]
                e = last.get("relmse")
                if e is None and reference is not None:
                    e = relmse(last["image"], reference)
                # Equal time: the spp that fits in the baseline's time at this rate.
                spp_eq = max(1, int(round(args.spp * target / seconds[n])))
                if n == baseline:
                    eq = dict(spp=args.spp, seconds=seconds[n], relmse=e)
                elif n in args.variants:
                    r = run_mitsuba(args, n, threads, args.spp, [spp_eq])["equal_time"][0]
                    eq = dict(spp=spp_eq, seconds=r["seconds"], relmse=r.get("relmse"))
                elif n == "aethc render":
                    r = run_aethc(args, threads, spp_eq, tmp)
                    eq = dict(spp=spp_eq, seconds=r["seconds"], relmse=relmse(r["image"],
                                                                               reference))
                else:
                    r = run_bench(args, threads, spp_eq, [n], tmp)[n]
                    eq = dict(spp=spp_eq, seconds=r["seconds"], relmse=relmse(r["image"],
                                                                               reference))
                table.append((n, med[n], cpu[n], seconds[n], e, eq, med[baseline] / med[n]))

            print("\nthreads %d (medians of %d; equal time: %.3f s, the time of %s at %d spp)"
                  % (threads, args.repetitions, target, baseline, args.spp))
            print("| renderer | M samples/s | M samples per CPU-s | s at %d spp | relMSE at %d spp "
                  "| spp at equal time | s | relMSE at equal time | %s / this (samples/s) |"
                  % (args.spp, args.spp, baseline))
            print("|---|---|---|---|---|---|---|---|---|")
            for n, rate, cpu_rate, secs, e, eq, ratio in table:
                print("| %s | %.3f | %s | %.3f | %s | %d | %.3f | %s | %.3f |"
                      % (n, rate * 1e-6, "%.3f" % (cpu_rate * 1e-6) if cpu_rate else "-", secs,
                         "%.5f" % e if e is not None else "-", eq["spp"],
                         eq["seconds"], "%.5f" % eq["relmse"] if eq["relmse"] is not None
                         else "-", ratio))
            for n in args.variants:
                util = statistics.median(r["cpu_per_wall"] for r in runs[n])
                line = "%s: CPU time / wall time %.2f during the timed render" % (n, util)
                if n in jit:
                    first = jit[n]
                    line += ("; first render %.3f s (median), of which JIT %.0f ms (codegen + "
                             "LLVM, cold cache) over %d kernels"
                             % (statistics.median(f["seconds"] for f in first),
                                statistics.median(f["jit_ms"] for f in first),
                                first[-1]["kernels"]))
                print(line)
            print(flush=True)
    return 0


def parse(argv):
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[2])
    parser.add_argument("--scene", default=os.path.join(ROOT, "examples", "scenes",
                                                        "cornell-box", "scene.xml"))
    parser.add_argument("--resolution", default="128x128")
    parser.add_argument("--spp", type=int, default=256)
    parser.add_argument("--max-depth", type=int, default=8)
    parser.add_argument("--threads", type=int, nargs="+", default=[1, 2])
    parser.add_argument("--repetitions", type=int, default=3)
    parser.add_argument("--variants", nargs="*", default=["scalar_rgb", "llvm_ad_rgb"])
    parser.add_argument("--reference", default=os.path.join(
        ROOT, "tests", "render", "references", "cornell-box.exr"),
        help="reference image ('' for none); NAME-stderr.exr beside it gives the floor")
    parser.add_argument("--bench", default=os.path.join(ROOT, "build", "release", "bin",
                                                        "bench_path_tracer"),
                        help="bench_path_tracer binary ('' to skip)")
    parser.add_argument("--aethc", help="also time `aethc render` of --integrator")
    parser.add_argument("--fast-traversal", action="store_true",
                        help="Aether with Embree's fast traversal, the one Mitsuba 3 uses "
                             "(default: Aether's robust one)")
    parser.add_argument("--integrator", default=os.path.join(ROOT, "examples", "integrators",
                                                             "path.aeth"))
    # Internal: one Mitsuba measurement (see worker()).
    parser.add_argument("--worker", action="store_true", help=argparse.SUPPRESS)
    parser.add_argument("--variant", help=argparse.SUPPRESS)
    parser.add_argument("--equal-spp", type=int, action="append", help=argparse.SUPPRESS)
    args = parser.parse_args(argv)
    if args.worker:
        args.threads = args.threads[0]
    elif not args.bench and not args.aethc:
        parser.error("nothing to compare with: pass --bench or --aethc")
    return args


if __name__ == "__main__":
    arguments = parse(sys.argv[1:])
    if arguments.worker:
        worker(arguments)
        sys.exit(0)
    sys.exit(main(arguments))
