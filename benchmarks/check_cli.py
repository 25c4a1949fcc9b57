"""check_cli.py AETHC [RUNS]

End-to-end time of `aethc check` on a generated 10 000-line module (the same module as
bench_check), against `aethc --version` run the same number of times in the same script: the
difference is the front end's share, the baseline the process start-up. Prints medians.
"""
import os
import statistics
import subprocess
import sys
import tempfile
import time

SAMPLER = """/// Sampler number {n}.
strategy sampler_{n}(roughness: float, wo: vec3) -> vec3 {{
    let u = uniform2();
    let r = sqrt(u.x) * roughness;
    let phi = 2 * pi * u.y + {n}.5;
    let z = sqrt(max(0, 1 - r * r));
    let h = normalize(vec3(r * cos(phi), r * sin(phi), z));
    let wi = 2 * dot(wo, h) * h - wo;
    return if wi.z > 0 {{ wi }} else {{ -wi }};
}}
"""


def median_seconds(command, runs):
    times = []
    for _ in range(runs):
        start = time.perf_counter()
        subprocess.run(command, check=True, stdout=subprocess.DEVNULL)
        times.append(time.perf_counter() - start)
    return statistics.median(times)


def main(argv):
    aethc = argv[1]
    runs = int(argv[2]) if len(argv) > 2 else 20
    with tempfile.TemporaryDirectory() as tmp:
        path = os.path.join(tmp, "check10k.aeth")
        with open(path, "w") as f:
            f.write("".join(SAMPLER.format(n=n) for n in range(1000)))
        check = median_seconds([aethc, "check", path], runs)
        startup = median_seconds([aethc, "--version"], runs)
    print("aethc check, 10 000 lines: %.1f ms (median of %d)" % (check * 1e3, runs))
    print("aethc --version (start-up baseline): %.1f ms" % (startup * 1e3))
    print("check / start-up: %.2f" % (check / startup))


if __name__ == "__main__":
    main(sys.argv)
