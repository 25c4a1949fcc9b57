"""Floating-point accuracy of the engine's densities and inverses at extreme inputs.

For strategies of the catalogue, at samples with u in {1e-12, 1e-7, 0.5, 1 - 1e-7} and at
grazing directions (cos theta = 1e-6), aether-symbolic-pdf evaluates the derived density and
the inverse (the preimage the forward guard keeps) in double and in float. The reference is
Herbie's: the same expressions (as the engine prints them) evaluated exactly, with mpmath at
60 digits, at the same inputs (x in double, or x rounded to float). The error of a result r
against the truth t, rounded to r's format, is log2(1 + the number of floats between r and t);
each must stay within 8 bits in double and 4 bits in float.

Known losses are listed in KNOWN_LOSSES and must still exceed the bound (a strict expected
failure): a fix makes the check fail until its entry is removed, so the list stays true.

Usage: accuracy_check.py PATH/TO/aether-symbolic-pdf [--report]
"""

import math
import re
import struct
import subprocess
import sys

import mpmath

mpmath.mp.dps = 60
DOUBLE_BITS = 8
FLOAT_BITS = 4
EXTREMES = [1e-12, 1e-7, 0.5, 1 - 1e-7]
GRAZING = 1e-6

PARAMETERS = {"alpha_b": "0.3", "alpha_g": "0.25", "cos_max": "0.8"}
# Directions about +z (grazing points exist), and the rest.
HEMISPHERE = ["cosine", "uniform_hemisphere", "phong_1", "phong_2", "phong_4", "phong_8", "phong_12"]
STRATEGIES = HEMISPHERE + ["uniform_sphere", "cone", "unit_disk", "sphere_phi_theta",
                           "beckmann_normal", "ggx_normal"]

# (strategy, point, precision) entries for losses not fixed yet. None are known: the
# simplifier's accuracy rewrites (expm1, x / (1 + x), (1 - z)(1 + z)) removed the
# cancellations of the Beckmann and GGX inverses near u = 0, and densities are evaluated in
# the point (not through the rounded preimage, whose 1 - u loses every bit near u = 1).
KNOWN_LOSSES = set()


def mpsqrt(v):
    return mpmath.sqrt(v) if v >= 0 else mpmath.nan


NAMESPACE = {
    "pi": mpmath.pi, "sqrt": mpsqrt, "exp": mpmath.exp, "log": mpmath.log, "sin": mpmath.sin,
    "cos": mpmath.cos, "tan": mpmath.tan, "asin": mpmath.asin, "acos": mpmath.acos,
    "atan": mpmath.atan, "atan2": mpmath.atan2, "abs": abs, "min": min, "max": max,
    "expm1": mpmath.expm1, "log1p": mpmath.log1p,
    "select": lambda c, a, b: a if c else b,
}


def compile_expr(text):
    # Integer literals become exact mpmath numbers (so 1/5 is not a double), '^' is '**'.
    text = re.sub(r"(?<![\[\w.])(\d+)(?![\w.\]])", r"mpf(\1)", text).replace("^", "**")
    return compile(text, "<engine>", "eval")


def evaluate(code, x, u, parameters):
    env = dict(NAMESPACE, mpf=mpmath.mpf, x=x, **parameters)
    env.update({f"u{j}": v for j, v in enumerate(u)})
    try:
        return eval(code, env)  # the engine's own printed expression
    except ZeroDivisionError:
        return mpmath.inf


def ordinal(value, fmt):
    if fmt == "d":
        (i,) = struct.unpack("<q", struct.pack("<d", value))
    else:
        (i,) = struct.unpack("<i", struct.pack("<f", value))
    return i if i >= 0 else -(i & (2 ** (63 if fmt == "d" else 31) - 1))


def to_float(v):
    try:
        return struct.unpack("<f", struct.pack("<f", v))[0]
    except OverflowError:
        return math.copysign(math.inf, v)


def bits(result, truth, fmt):
    """Herbie's error; a pole (the exact value infinite) must give an infinite result."""
    if mpmath.isnan(truth) or math.isnan(result):
        return 0.0 if mpmath.isnan(truth) and math.isnan(result) else math.inf
    t = float(truth) if fmt == "d" else to_float(float(truth))
    if math.isinf(t) or math.isinf(result):
        return 0.0 if t == result else math.inf
    return math.log2(1 + abs(ordinal(result, fmt) - ordinal(t, fmt)))


def run(tool, lines):
    out = subprocess.run([tool], input="".join(lines), capture_output=True, text=True, check=True)
    return out.stdout.splitlines()


def points_for(name, tool):
    """Query points: images of the extreme samples, then grazing directions."""
    samples = [(u, 0.3) for u in EXTREMES] + [(0.5, u) for u in EXTREMES if u != 0.5]
    out = run(tool, [f"sample {name} {a!r} {b!r}\n" for a, b in samples])
    points = []
    for (a, b), line in zip(samples, out):
        fields = line.split()
        points.append((f"u = ({a:.8g}, {b:.8g})", [float(v) for v in fields[1:-2]]))
    if name in HEMISPHERE:
        s = math.sqrt(1 - GRAZING * GRAZING)
        points.append(("cos theta = 1e-6", [s * math.cos(1.0), s * math.sin(1.0), GRAZING]))
    return points


def main():
    tool = sys.argv[1]
    report = "--report" in sys.argv
    parameters = {k: mpmath.mpf(v) for k, v in PARAMETERS.items()}
    failures = 0
    worst = {}
    seen_losses = set()
    for name in STRATEGIES:
        exprs = run(tool, [f"exprs {name}\n"])
        density = {}
        inverse = {}
        for line in exprs[1:-1]:
            if line.startswith("density "):
                _, k, text = line.split(" ", 2)
                density[int(k)] = compile_expr(text)
            else:
                _, k, j, text = line.split(" ", 3)
                inverse.setdefault(int(k), {})[int(j)] = compile_expr(text)
        points = points_for(name, tool)
        out = run(tool, [f"point {name} " + " ".join(repr(c) for c in x) + "\n" for _, x in points])
        worst[name] = [0.0, 0.0]
        for (label, x), line in zip(points, out):
            fields = line.split()
            if fields[1] == "none":
                failures += 1
                print(f"FAIL {name} at {label}: no preimage passes the guard")
                continue
            k = int(fields[1])
            values = [float(v) for v in fields[2:]]
            n = len(inverse[k])
            pdf_f, u_d, u_f = values[1], values[2:2 + n], values[2 + n:]
            for fmt, xs, us, limit, density_result in (
                ("d", x, u_d, DOUBLE_BITS, values[0]),
                ("f", [to_float(c) for c in x], u_f, FLOAT_BITS, pdf_f),
            ):
                xm = [mpmath.mpf(c) for c in xs]
                u_true = [evaluate(inverse[k][j], xm, [], parameters) for j in range(n)]
                p_true = evaluate(density[k], xm, [], parameters)
                errors = [bits(r, t, fmt) for r, t in zip(us, u_true)]
                # In double the pdf column is the guarded sum, which is the density here.
                errors.append(bits(density_result, p_true, fmt))
                column = 0 if fmt == "d" else 1
                worst[name][column] = max(worst[name][column], max(errors))
                precision = "double" if fmt == "d" else "float"
                known = (name, label, precision) in KNOWN_LOSSES
                lossy = max(errors) > limit
                summary = f"bits of error (u..., density) = {[round(e, 1) for e in errors]}"
                if known:
                    seen_losses.add((name, label, precision))
                if lossy != known:
                    failures += 1
                    what = "FAIL" if lossy else "FIXED (remove from KNOWN_LOSSES)"
                    print(f"{what} {name} at {label} ({precision}): {summary}")
                elif lossy and report:
                    print(f"known loss: {name} at {label} ({precision}): {summary}")
    for loss in sorted(KNOWN_LOSSES - seen_losses):
        failures += 1
        print(f"FAIL: known loss {loss} was not measured")
    if report or failures:
        print(f"{'strategy':20} {'double (bits)':>14} {'float (bits)':>13}  (worst, known losses included)")
        for name in STRATEGIES:
            print(f"{name:20} {worst[name][0]:14.1f} {worst[name][1]:13.1f}")
    print(f"{len(STRATEGIES)} strategies, {failures} failures")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
