"""Cross-checks the symbolic engine's densities against independent references.

For every strategy of the engine's catalogue (compiler/symbolic/catalog/strategies.cpp), the
same forward map is built here in sympy; at fixed random samples u the engine's pdf(f(u)),
printed by aether-symbolic-pdf, must agree with

  * sympy's derivation: 1 / |det J| for maps onto the plane, 1 / sqrt(det(J^T J)) (the Gram
    determinant) for maps onto a surface in 3-D, J the Jacobian of the map, differentiated by
    sympy and evaluated with mpmath at 50 digits; and
  * the closed form of the density in the point (docs: REFERENCE.md section 3), in mpmath,

to a relative error below 1e-9. The engine evaluates in double, at x rounded to double, and
its preimage is recomputed from that x: rounding contributes ~1e-15 times the conditioning of
the inverse (at most ~1e4 for u kept in [0.001, 0.999]), so 1e-9 leaves room only for a wrong
density, which is off by O(1). A 50/50 mixture selects its component by u0 < 1/2, so its pdf at
a point sums both components; it is checked against the closed form only.

Usage: sympy_check.py PATH/TO/aether-symbolic-pdf
"""

import random
import subprocess
import sys

import mpmath
import sympy as sp

mpmath.mp.dps = 50
TOLERANCE = 1e-9
SAMPLES = 40
SEED = 20261213

u0, u1 = sp.symbols("u0 u1", real=True)
PI = sp.pi

WO = [sp.Rational("0.48"), sp.Rational("0.6"), sp.Rational("0.64")]
ETA = sp.Rational("0.7")
ALPHA_B = sp.Rational("0.3")
ALPHA_G = sp.Rational("0.25")
COS_MAX = sp.Rational("0.8")
BLINN_N = 6
V0 = [sp.Rational("0.5"), -1, 2]
V1 = [2, sp.Rational("0.25"), 1]
V2 = [-1, 1, 3]


def vec(*c):
    return sp.Matrix(c)


def spherical(cos_theta, v):
    sin_theta = sp.sqrt(1 - cos_theta**2)
    phi = 2 * PI * v
    return vec(sin_theta * sp.cos(phi), sin_theta * sp.sin(phi), cos_theta)


def reflect(wo, h):
    return -wo + 2 * wo.dot(h) * h


def refract(wo, h, eta):
    d = wo.dot(h)
    return -eta * wo + (eta * d - sp.sqrt(1 - eta**2 * (1 - d**2))) * h


def beckmann_cos(u):
    return (1 - ALPHA_B**2 * sp.log(1 - u)) ** sp.Rational(-1, 2)


def ggx_cos(u):
    return (1 + ALPHA_G**2 * u / (1 - u)) ** sp.Rational(-1, 2)


def concentric(u):
    a, b = 2 * u0 - 1, 2 * u1 - 1
    if abs(2 * u[1] - 1) < abs(2 * u[0] - 1):
        r, phi = a, PI / 4 * (b / a)
    else:
        r, phi = b, PI / 2 - PI / 4 * (a / b)
    return vec(r * sp.cos(phi), r * sp.sin(phi))


WO_V = vec(*WO)
TRIANGLE = vec(*V0) + (1 - sp.sqrt(u0)) * (vec(*V1) - vec(*V0)) + (u1 * sp.sqrt(u0)) * (
    vec(*V2) - vec(*V0)
)

# Forward maps: a function of the numeric sample (only piecewise maps look at it).
MAPS = {
    "uniform_hemisphere": lambda u: spherical(u0, u1),
    "unit_disk": lambda u: vec(sp.sqrt(u0) * sp.cos(2 * PI * u1), sp.sqrt(u0) * sp.sin(2 * PI * u1)),
    "triangle": lambda u: TRIANGLE,
    "sphere_phi_theta": lambda u: vec(
        sp.sin(PI * u0) * sp.cos(2 * PI * u1), sp.sin(PI * u0) * sp.sin(2 * PI * u1), sp.cos(PI * u0)
    ),
    "cosine": lambda u: spherical(sp.sqrt(1 - u0), u1),
    "blinn_phong": lambda u: reflect(WO_V, spherical(u0 ** sp.Rational(1, BLINN_N + 1), u1)),
    "cone": lambda u: spherical(1 - u0 * (1 - COS_MAX), u1),
    "beckmann_normal": lambda u: spherical(beckmann_cos(u0), u1),
    "beckmann_reflection": lambda u: reflect(WO_V, spherical(beckmann_cos(u0), u1)),
    "beckmann_refraction": lambda u: refract(WO_V, spherical(beckmann_cos(u0), u1), ETA),
    "uniform_sphere": lambda u: spherical(1 - 2 * u0, u1),
    "concentric_disk": concentric,
    "ggx_normal": lambda u: spherical(ggx_cos(u0), u1),
    "ggx_reflection": lambda u: reflect(WO_V, spherical(ggx_cos(u0), u1)),
    "ggx_refraction": lambda u: refract(WO_V, spherical(ggx_cos(u0), u1), ETA),
}
for n in (1, 2, 4, 8, 12):
    MAPS[f"phong_{n}"] = lambda u, n=n: spherical(u0 ** sp.Rational(1, n + 1), u1)
MIXTURES = ("mix_cosine_uniform", "mix_cosine_phong8")


def mp(v):
    return mpmath.mpf(sp.Float(v, 60)) if not isinstance(v, mpmath.mpf) else v


def normalize(v):
    n = mpmath.sqrt(sum(c * c for c in v))
    return [c / n for c in v]


def upper(v):
    return v if v[2] >= 0 else [-c for c in v]


def dot(a, b):
    return sum(p * q for p, q in zip(a, b))


def beckmann_d(z, alpha):
    tan2 = (1 - z * z) / (z * z)
    return mpmath.exp(-tan2 / alpha**2) / (mpmath.pi * alpha**2 * z**4)


def ggx_d(z, alpha):
    return alpha**2 / (mpmath.pi * ((alpha**2 - 1) * z * z + 1) ** 2)


def reflection_pdf(x, d, alpha):
    wo = [mp(c) for c in WO]
    # The sampled h is in the upper hemisphere; normalize(wo + x) is -h where wo.h < 0.
    h = upper(normalize([a + b for a, b in zip(wo, x)]))
    return d(h[2], alpha) * h[2] / (4 * abs(dot(wo, h)))


def refraction_pdf(x, d, alpha):
    # h = normalize(eta wo + x), turned into the upper hemisphere; dw_h / dw_x =
    # |x.h| / (eta wo.h + x.h)^2 (Walter et al. 2007 with eta = n1 / n2).
    wo = [mp(c) for c in WO]
    eta = mp(ETA)
    h = upper(normalize([eta * a + b for a, b in zip(wo, x)]))
    return d(h[2], alpha) * h[2] * abs(dot(x, h)) / (eta * dot(wo, h) + dot(x, h)) ** 2


def triangle_area():
    e1 = [mp(a) - mp(b) for a, b in zip(V1, V0)]
    e2 = [mp(a) - mp(b) for a, b in zip(V2, V0)]
    c = [e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2], e1[0] * e2[1] - e1[1] * e2[0]]
    return mpmath.sqrt(dot(c, c)) / 2


def closed_form(name, x):
    pi = mpmath.pi
    z = x[-1]
    if name in ("uniform_hemisphere",):
        return 1 / (2 * pi)
    if name in ("unit_disk", "concentric_disk"):
        return 1 / pi
    if name == "triangle":
        return 1 / triangle_area()
    if name == "sphere_phi_theta":
        return 1 / (2 * pi**2 * mpmath.sqrt(x[0] ** 2 + x[1] ** 2))
    if name == "cosine":
        return z / pi
    if name.startswith("phong_"):
        n = int(name.split("_")[1])
        return (n + 1) * z**n / (2 * pi)
    if name == "blinn_phong":
        wo = [mp(c) for c in WO]
        h = upper(normalize([a + b for a, b in zip(wo, x)]))
        return (BLINN_N + 1) * h[2] ** BLINN_N / (2 * pi) / (4 * abs(dot(wo, h)))
    if name == "cone":
        return 1 / (2 * pi * (1 - mp(COS_MAX)))
    if name == "beckmann_normal":
        return beckmann_d(z, mp(ALPHA_B)) * z
    if name == "beckmann_reflection":
        return reflection_pdf(x, beckmann_d, mp(ALPHA_B))
    if name == "beckmann_refraction":
        return refraction_pdf(x, beckmann_d, mp(ALPHA_B))
    if name == "uniform_sphere":
        return 1 / (4 * pi)
    if name == "ggx_normal":
        return ggx_d(z, mp(ALPHA_G)) * z
    if name == "ggx_reflection":
        return reflection_pdf(x, ggx_d, mp(ALPHA_G))
    if name == "ggx_refraction":
        return refraction_pdf(x, ggx_d, mp(ALPHA_G))
    if name == "mix_cosine_uniform":
        return (z / pi + 1 / (2 * pi)) / 2
    if name == "mix_cosine_phong8":
        return (z / pi + 9 * z**8 / (2 * pi)) / 2
    raise KeyError(name)


class SympyDensity:
    """1 / sqrt(det(J^T J)) (1 / |det J| for square maps) of a map, J derived once per branch."""

    def __init__(self, forward):
        self.forward = forward
        self.cache = {}

    def __call__(self, u):
        f = sp.ImmutableMatrix(self.forward(u))
        if f not in self.cache:
            self.cache[f] = sp.lambdify((u0, u1), f.jacobian([u0, u1]), "mpmath")
        # The Jacobian is sympy's; its determinant is taken in mpmath at 50 digits, which is
        # exact enough and far cheaper than a symbolic determinant of the refraction map.
        j = mpmath.matrix(self.cache[f](*[mp(c) for c in u]))
        if j.rows == 2:
            return 1 / abs(mpmath.det(j))
        return 1 / mpmath.sqrt(mpmath.det(j.T * j))


def relative(a, b):
    return abs(mp(a) - b) / abs(b)


def main():
    tool = sys.argv[1]
    rng = random.Random(SEED)
    names = list(MAPS) + list(MIXTURES)
    samples = [(name, [rng.uniform(0.001, 0.999) for _ in range(2)]) for name in names for _ in range(SAMPLES)]
    query = "".join(f"sample {n} {u[0]!r} {u[1]!r}\n" for n, u in samples)
    out = subprocess.run([tool], input=query, capture_output=True, text=True, check=True).stdout
    worst = {n: [0, 0] for n in names}
    densities = {n: SympyDensity(MAPS[n]) for n in MAPS}
    failures = 0
    for (name, u), line in zip(samples, out.splitlines(), strict=True):
        fields = line.split()
        assert fields[0] == name, line
        values = [mpmath.mpf(v) for v in fields[1:]]
        x, pdf = values[:-2], values[-2]
        errors = [relative(pdf, closed_form(name, x))]
        if name in densities:
            errors.append(relative(pdf, densities[name](u)))
        for k, e in enumerate(errors):
            worst[name][k] = max(worst[name][k], e)
        if max(errors) >= TOLERANCE:
            failures += 1
            print(f"FAIL {name} at u = {u}: pdf {fields[-2]}, relative errors {[float(e) for e in errors]}")
    print(f"{'strategy':22} {'vs closed form':>15} {'vs sympy Jacobian':>18}")
    for name in names:
        jac = f"{float(worst[name][1]):18.2e}" if name in densities else f"{'(mixture)':>18}"
        print(f"{name:22} {float(worst[name][0]):15.2e} {jac}")
    print(f"{len(names)} strategies, {len(samples)} points, {failures} failures")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
