// Round trips through the inverter: for 1000 random samples u of each strategy, x = f(u) must
// have u among its preimages that pass the forward-map guard, and (for one-to-one maps) only
// u; the derived pdf(x) must equal the Jacobian density at u. One strategy per pattern.
#include "symbolic/context.h"
#include "symbolic/evaluate.h"
#include "symbolic/invert.h"
#include "symbolic/ops.h"
#include "symbolic/pdf.h"
#include "symbolic/printer.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <functional>
#include <numbers>
#include <random>

using namespace aether::symbolic;

namespace {

struct RoundTrip {
    int validPreimages = 1; // how many preimages every point has (2 for a two-to-one map)
    double uLo = 0.0;       // uniforms drawn from [uLo, 1 - uLo]
    // Whether the sample at the bindings' uniforms is a point of the density's support (all
    // are where this is empty); one that is not has no valid preimage and density 0.
    std::function<bool(const Bindings&)> inSupport;
};

// Checks the round trip at 1000 random samples. Tolerances: the solved u reproduce the sample
// to 1e-6 (the inverses are well conditioned away from measure-zero sets; the worst case over
// these samples is ~1e-10), and the pdf matches the density at the sample to 1e-6 relative.
void CheckRoundTrip(Expr output, Expr point, Bindings b, const RoundTrip& expect,
                    const std::vector<std::string>& patterns) {
    Result<PdfForm> pdf = DerivePdf(output, point);
    INFO(ToString(output));
    REQUIRE(pdf);
    for (const std::string& name : patterns) {
        INFO("pattern " << name);
        CHECK(std::find(pdf->inverse.patterns.begin(), pdf->inverse.patterns.end(), name)
              != pdf->inverse.patterns.end());
    }
    const std::vector<Expr>& guards = pdf->guards;
    std::mt19937_64 rng(1234);
    std::uniform_real_distribution<double> dist(expect.uLo, 1 - expect.uLo);
    const std::size_t n = pdf->inverse.preimages.front().u.size();
    int failures = 0;
    for (int i = 0; i < 1000; ++i) {
        b.uniforms.clear();
        for (std::size_t j = 0; j < n; ++j) {
            b.uniforms.push_back(dist(rng));
        }
        b.parameters[point->name()] = Evaluate(output, b);
        int valid = 0;
        bool found = false;
        for (std::size_t k = 0; k < guards.size(); ++k) {
            if (EvaluateScalar(guards[k], b) == 0) {
                continue;
            }
            ++valid;
            bool same = true;
            for (std::size_t j = 0; j < n; ++j) {
                same &= std::fabs(EvaluateScalar(pdf->inverse.preimages[k].u[j], b) - b.uniforms[j])
                        < 1e-6;
            }
            found |= same;
        }
        const double actual = EvaluateScalar(pdf->pdf, b);
        if (expect.inSupport && !expect.inSupport(b)) {
            if ((valid != 0 || actual != 0) && failures++ < 3) {
                INFO("u = " << b.uniforms[0] << ", " << (n > 1 ? b.uniforms[1] : 0.0)
                            << " is off the support: valid preimages " << valid << ", pdf "
                            << actual);
                CHECK(false);
            }
            continue;
        }
        const double expected = expect.validPreimages * EvaluateScalar(pdf->density.atSample, b);
        const bool ok = found && valid == expect.validPreimages
                        && std::fabs(actual - expected) <= 1e-6 * std::fabs(expected);
        if (!ok && failures++ < 3) {
            INFO("u = " << b.uniforms[0] << ", " << (n > 1 ? b.uniforms[1] : 0.0)
                        << "; valid preimages " << valid << ", found " << found << ", pdf "
                        << actual << " vs " << expected);
            CHECK(ok);
        }
    }
    CHECK(failures == 0);
}

Expr CosineHemisphere(Context& ctx) {
    Expr u0 = ctx.Uniform(0);
    Expr phi = 2 * ctx.Pi() * ctx.Uniform(1);
    return MakeVector({Sqrt(u0) * Cos(phi), Sqrt(u0) * Sin(phi), Sqrt(1 - u0)});
}

Value Frame() {
    return Value{Shape::Matrix(3), {1, 0, 0, 0, 0.6, 0.8, 0, -0.8, 0.6}};
}

} // namespace

TEST_CASE("inverting the cosine hemisphere: components, polar pair", "[symbolic][invert]") {
    Context ctx;
    CheckRoundTrip(CosineHemisphere(ctx), ctx.Parameter("x", Shape::Vector(3)), {}, {},
                   {"linear-vector", "polar-pair", "single-unknown"});
}

TEST_CASE("the cosine density is exactly 0 below the hemisphere", "[symbolic][invert]") {
    Context ctx;
    Expr x = ctx.Parameter("x", Shape::Vector(3));
    Result<PdfForm> pdf = DerivePdf(CosineHemisphere(ctx), x);
    REQUIRE(pdf);
    Bindings b;
    b.parameters["x"] = Value::Vector({0, 0.6, -0.8});
    CHECK(EvaluateScalar(pdf->pdf, b) == 0.0);
    b.parameters["x"] = Value::Vector({0, 0.6, 0.8});
    CHECK(EvaluateScalar(pdf->pdf, b) == Approx(0.8 / std::numbers::pi));
    b.parameters["x"] = Value::Vector({3, 0, 0}); // off the sphere: no preimage either
    CHECK(EvaluateScalar(pdf->pdf, b) == 0.0);
    b.parameters["x"] = Value::Vector({0, 0, 0});
    CHECK(EvaluateScalar(pdf->pdf, b) == 0.0);
}

TEST_CASE("single-unknown peeling through expm1 and log1p", "[symbolic][invert]") {
    Context ctx;
    // The forms the accuracy rewrites produce must invert too: a user's map may contain them.
    CheckRoundTrip(MakeVector({Log1p(ctx.Uniform(0)), Expm1(ctx.Uniform(1) / 2) + 1}),
                   ctx.Parameter("x", Shape::Vector(2)), {}, {}, {"single-unknown"});
}

TEST_CASE("an angle within half a turn has one arc candidate", "[symbolic][invert]") {
    Context ctx;
    // cos over [pi, 2 pi] and sin over [pi/2, 3 pi/2]: one branch of acos and asin each,
    // mirrored into the angle's half turn; periodic copies would be candidates for the guard
    // to reject.
    const Expr point = ctx.Parameter("x", Shape::Vector(2));
    const Expr output =
        MakeVector({Cos(ctx.Pi() * (1 + ctx.Uniform(0))),
                    Sin(ctx.Pi() * (ctx.Uniform(1) + ctx.Literal(Rational(1, 2))))});
    CheckRoundTrip(output, point, {}, {}, {"single-unknown"});
    Result<PdfForm> pdf = DerivePdf(output, point);
    REQUIRE(pdf);
    CHECK(pdf->inverse.preimages.size() == 1);
}

TEST_CASE("inverting the uniform sphere", "[symbolic][invert]") {
    Context ctx;
    Expr z = 1 - 2 * ctx.Uniform(0);
    Expr r = Sqrt(1 - z * z);
    Expr phi = 2 * ctx.Pi() * ctx.Uniform(1);
    CheckRoundTrip(MakeVector({r * Cos(phi), r * Sin(phi), z}),
                   ctx.Parameter("x", Shape::Vector(3)), {}, {}, {"polar-pair"});
}

TEST_CASE("inverting a point on a triangle: barycentric solve", "[symbolic][invert]") {
    Context ctx;
    Expr v0 = ctx.Parameter("v0", Shape::Vector(3));
    Expr v1 = ctx.Parameter("v1", Shape::Vector(3));
    Expr v2 = ctx.Parameter("v2", Shape::Vector(3));
    Expr s = Sqrt(ctx.Uniform(0));
    Expr p = v0 + (1 - s) * (v1 - v0) + (ctx.Uniform(1) * s) * (v2 - v0);
    Bindings b;
    b.parameters["v0"] = Value::Vector({0.5, -1, 2});
    b.parameters["v1"] = Value::Vector({2, 0.25, 1});
    b.parameters["v2"] = Value::Vector({-1, 1, 3});
    Expr x = ctx.Parameter("x", Shape::Vector(3));
    CheckRoundTrip(p, x, b, {}, {"linear-vector", "single-unknown"});
    // A point off the triangle's plane fails the coplanarity (forward) guard.
    Result<PdfForm> pdf = DerivePdf(p, x);
    b.parameters["x"] = Value::Vector({0.5, 0, 2.5});
    CHECK(EvaluateScalar(pdf->pdf, b) == 0.0);
}

TEST_CASE("inverting a direction in an orthonormal frame: the transpose", "[symbolic][invert]") {
    Context ctx;
    Expr frame = ctx.Parameter("F", Shape::Matrix(3), true);
    Bindings b;
    b.parameters["F"] = Frame();
    CheckRoundTrip(ToWorld(frame, CosineHemisphere(ctx)), ctx.Parameter("x", Shape::Vector(3)), b,
                   {}, {"linear-vector", "polar-pair"});
}

TEST_CASE("inverting a ray-plane hit: direction = normalize(x - o)", "[symbolic][invert]") {
    Context ctx;
    Expr o = ctx.Parameter("o", Shape::Vector(3));
    Expr q = ctx.Parameter("q", Shape::Vector(3));
    Expr n = ctx.Parameter("n", Shape::Vector(3));
    Expr frame = ctx.Parameter("F", Shape::Matrix(3), true);
    Expr d = ToWorld(frame, CosineHemisphere(ctx));
    Expr hit = o + (Dot(q - o, n) / Dot(d, n)) * d;
    Bindings b;
    b.parameters["o"] = Value::Vector({0.1, 0.2, -0.3});
    b.parameters["q"] = Value::Vector({0.4, -0.2, 2.0});
    b.parameters["n"] = Value::Vector({0.3, -0.2, 2.0});
    b.parameters["F"] = Frame();
    // A ray goes forward: where the direction meets the plane behind the origin (t < 0), the
    // point is the hit of no ray from o, and the guard, which checks the direction towards
    // the point, rejects both candidates.
    RoundTrip forward;
    forward.inSupport = [t = Dot(q - o, n) / Dot(d, n)](const Bindings& at) {
        return EvaluateScalar(t, at) > 0;
    };
    CheckRoundTrip(hit, ctx.Parameter("x", Shape::Vector(3)), b, forward,
                   {"scaled-unit-vector", "linear-vector", "polar-pair"});
}

TEST_CASE("inverting a reflection about a sampled half vector", "[symbolic][invert]") {
    Context ctx;
    Expr wo = ctx.Parameter("wo", Shape::Vector(3));
    // A Phong-like lobe of half vectors: cos(theta_h) = u0^(1/5).
    Expr c = Pow(ctx.Uniform(0), Rational(1, 5));
    Expr sn = Sqrt(1 - c * c);
    Expr phi = 2 * ctx.Pi() * ctx.Uniform(1);
    Expr h = MakeVector({sn * Cos(phi), sn * Sin(phi), c});
    Expr wi = -wo + 2 * Dot(wo, h) * h;
    Bindings b;
    b.parameters["wo"] = Value::Vector({0.48, 0.6, 0.64});
    CheckRoundTrip(wi, ctx.Parameter("x", Shape::Vector(3)), b, {},
                   {"scaled-unit-vector", "polar-pair"});
}

TEST_CASE("inverting a camera ray: normalize of (a, b, 1)", "[symbolic][invert]") {
    Context ctx;
    Expr ray =
        Normalize(MakeVector({2 * ctx.Uniform(0) - 1, 2 * ctx.Uniform(1) - 1, ctx.Literal(1)}));
    CheckRoundTrip(ray, ctx.Parameter("x", Shape::Vector(3)), {}, {},
                   {"normalized-vector", "linear-vector", "single-unknown"});
}

TEST_CASE("a quadratic has both roots as preimages", "[symbolic][invert]") {
    Context ctx;
    Expr u = ctx.Uniform(0);
    Expr out = 4 * (u - ctx.Literal(1, 2)) * (u - ctx.Literal(1, 2)) + u * 0;
    Expr x = ctx.Parameter("x");
    CheckRoundTrip(out, x, {}, {2, 0.0, {}}, {"single-unknown"});
    // Against the analytic density: P(X <= x) = sqrt(x), so pdf(x) = 1 / (2 sqrt(x)).
    Result<PdfForm> pdf = DerivePdf(out, x);
    CHECK(EvaluateScalar(pdf->pdf, {{}, {{"x", Value::Scalar(0.36)}}}) == Approx(1 / 1.2));
    // And a genuine quadratic in u: u^2 + u.
    Result<PdfForm> q = DerivePdf(u * u + u, x);
    REQUIRE(q);
    CHECK(q->inverse.preimages.size() == 2);
    CHECK(EvaluateScalar(q->pdf, {{}, {{"x", Value::Scalar(0.75)}}}) == Approx(0.5));
}

TEST_CASE("square roots are guarded by sign", "[symbolic][invert]") {
    Context ctx;
    Expr x = ctx.Parameter("x");
    Result<PdfForm> pdf = DerivePdf(Sqrt(ctx.Uniform(0)), x);
    REQUIRE(pdf);
    CHECK(EvaluateScalar(pdf->pdf, {{}, {{"x", Value::Scalar(0.5)}}}) == Approx(1.0));
    CHECK(EvaluateScalar(pdf->pdf, {{}, {{"x", Value::Scalar(-0.5)}}}) == 0.0);
    CheckRoundTrip(Sqrt(ctx.Uniform(0)), x, {}, {}, {"single-unknown"});
}

TEST_CASE("a cosine is inverted on every period and the guard keeps one", "[symbolic][invert]") {
    Context ctx;
    Expr x = ctx.Parameter("x");
    Expr out = Cos(ctx.Pi() * ctx.Uniform(0));
    CheckRoundTrip(out, x, {}, {}, {"single-unknown"});
    Result<PdfForm> pdf = DerivePdf(out, x);
    CHECK(EvaluateScalar(pdf->pdf, {{}, {{"x", Value::Scalar(0.6)}}})
          == Approx(1 / (std::numbers::pi * 0.8)));
}

TEST_CASE("linear systems: 2x2 in the uniforms, 3x3 over constant vectors", "[symbolic][invert]") {
    Context ctx;
    Expr u0 = ctx.Uniform(0);
    Expr u1 = ctx.Uniform(1);
    CheckRoundTrip(MakeVector({u0 + u1, u0 - 2 * u1}), ctx.Parameter("x", Shape::Vector(2)), {}, {},
                   {"linear-system"});
    Expr a = ctx.Parameter("a", Shape::Vector(3));
    Expr b = ctx.Parameter("b", Shape::Vector(3));
    Expr c = ctx.Parameter("c", Shape::Vector(3));
    Bindings bind;
    bind.parameters["a"] = Value::Vector({1, 0.2, 0});
    bind.parameters["b"] = Value::Vector({0.3, 1, 0.1});
    bind.parameters["c"] = Value::Vector({0, 0.5, 2});
    CheckRoundTrip(u0 * a + u1 * b + ctx.Uniform(2) * c, ctx.Parameter("x", Shape::Vector(3)), bind,
                   {}, {"linear-vector", "single-unknown"});
}

TEST_CASE("an inversion failure names the subexpression and its source tag", "[symbolic][invert]") {
    Context ctx;
    Expr u = ctx.Uniform(0);
    Expr hard = u + Sin(u);
    ctx.SetSourceTag(hard, 17);
    Result<Inverse> r = Invert(hard, ctx.Parameter("x"));
    REQUIRE_FALSE(r);
    CHECK(r.error().subexpression == hard);
    CHECK(r.error().tag == 17);
    CHECK_THAT(r.error().message, Catch::Matchers::Contains("several functions"));
    Result<Inverse> none = Invert(Atan2(u, u * u + 1), ctx.Parameter("x"));
    REQUIRE_FALSE(none);
    CHECK(ToString(none.error().subexpression) == "atan2(u0, 1 + u0^2)");
}

TEST_CASE("barycentric weights summing to 1 are solved over the edges", "[symbolic][invert]") {
    Context ctx;
    Expr v0 = ctx.Parameter("v0", Shape::Vector(3));
    Expr v1 = ctx.Parameter("v1", Shape::Vector(3));
    Expr v2 = ctx.Parameter("v2", Shape::Vector(3));
    Expr s = Sqrt(ctx.Uniform(0));
    Expr b1 = 1 - s;
    Expr b2 = ctx.Uniform(1) * s;
    Expr p = (1 - b1 - b2) * v0 + b1 * v1 + b2 * v2;
    // The triangle's plane passes through the origin, where the vertices' own Gram matrix is
    // singular: only the edge form can solve it.
    Bindings b;
    b.parameters["v0"] = Value::Vector({1, 0, 0});
    b.parameters["v1"] = Value::Vector({0, 2, 0});
    b.parameters["v2"] = Value::Vector({-1, -1, 0});
    Expr x = ctx.Parameter("x", Shape::Vector(3));
    CheckRoundTrip(p, x, b, {}, {"linear-vector", "single-unknown"});
    Result<PdfForm> pdf = DerivePdf(p, x);
    REQUIRE(pdf);
    CHECK(IsConstant(pdf->density.factor));
    b.parameters["x"] = Value::Vector({0, 0.5, 0});
    CHECK(EvaluateScalar(pdf->pdf, b) == Approx(1 / 2.5)); // the area is 2.5
}

TEST_CASE("piecewise outputs are inverted branch by branch", "[symbolic][invert]") {
    Context ctx;
    Expr u = ctx.Uniform(0);
    // The tent map: two-to-one onto [0, 1], density 1/2 on each branch.
    Expr tent = Select(Lt(u, ctx.Literal(1, 2)), 2 * u, 2 - 2 * u);
    Expr x = ctx.Parameter("x");
    CheckRoundTrip(tent, x, {}, {2, 0.0, {}}, {"piecewise", "single-unknown"});
    Result<PdfForm> pdf = DerivePdf(tent, x);
    CHECK(EvaluateScalar(pdf->pdf, {{}, {{"x", Value::Scalar(0.3)}}}) == Approx(1.0));
    CHECK(EvaluateScalar(pdf->pdf, {{}, {{"x", Value::Scalar(1.3)}}}) == 0.0);
}

TEST_CASE("a uniform the output does not determine is an error", "[symbolic][invert]") {
    Context ctx;
    // u1 only picks a side that both sides agree on: no equation determines it.
    Expr out = Select(Lt(ctx.Uniform(1), ctx.Literal(1, 2)), ctx.Uniform(0), ctx.Uniform(0));
    Result<Inverse> r = Invert(out + 0 * ctx.Uniform(1), ctx.Parameter("x"));
    REQUIRE_FALSE(r);
    CHECK(ToString(r.error().subexpression) == "u1");
}

TEST_CASE("the concentric disk mapping: selects, polar pairs, density 1/pi", "[symbolic][invert]") {
    Context ctx;
    Expr a = 2 * ctx.Uniform(0) - 1;
    Expr b = 2 * ctx.Uniform(1) - 1;
    Expr wedge = Lt(Abs(b), Abs(a));
    Expr r = Select(wedge, a, b);
    Expr phi = Select(wedge, ctx.Pi() / 4 * (b / a), ctx.Pi() / 2 - ctx.Pi() / 4 * (a / b));
    Expr disk = MakeVector({r * Cos(phi), r * Sin(phi)});
    Expr x = ctx.Parameter("x", Shape::Vector(2));
    Result<PdfForm> pdf = DerivePdf(disk, x);
    REQUIRE(pdf);
    CHECK(ToString(pdf->density.factor) == "1 / pi");
    CheckRoundTrip(disk, x, {}, {}, {"piecewise", "linear-vector", "polar-pair"});
}

TEST_CASE("a branch taken on a set of measure zero is dropped when it cannot be solved",
          "[symbolic][invert]") {
    Context ctx;
    // The concentric disk with its guard at the centre: where a = b = 0 the angle is 0, and
    // that branch, (b, 0), does not determine u0. It carries no probability.
    Expr a = 2 * ctx.Uniform(0) - 1;
    Expr b = 2 * ctx.Uniform(1) - 1;
    Expr wedge = Lt(Abs(b), Abs(a));
    Expr r = Select(wedge, a, b);
    Expr phi = Select(
        wedge, ctx.Pi() / 4 * (b / a),
        Select(Ne(b, ctx.Literal(0)), ctx.Pi() / 2 - ctx.Pi() / 4 * (a / b), ctx.Literal(0)));
    Expr disk = MakeVector({r * Cos(phi), r * Sin(phi)});
    Expr x = ctx.Parameter("x", Shape::Vector(2));
    CheckRoundTrip(disk, x, {}, {}, {"piecewise", "linear-vector", "polar-pair"});
    Result<PdfForm> pdf = DerivePdf(disk, x);
    REQUIRE(pdf);
    CHECK(EvaluateScalar(pdf->pdf, {{}, {{"x", Value::Vector({0.3, -0.5})}}})
          == Approx(1 / std::numbers::pi));
    CHECK(EvaluateScalar(pdf->pdf, {{}, {{"x", Value::Vector({-0.1, 0.7})}}})
          == Approx(1 / std::numbers::pi));
    // A condition that holds on a set of positive measure is no excuse: u1 < 1/2 is half of
    // the square, and the error stands.
    Expr out = Select(Lt(ctx.Uniform(1), ctx.Literal(1, 2)), ctx.Uniform(0), ctx.Uniform(0));
    REQUIRE_FALSE(Invert(out + 0 * ctx.Uniform(1), ctx.Parameter("y")));
    // Nor is an equation that holds where a piecewise expression is flat: max(u1, 1/2) = 1/2
    // on half of the square.
    Expr flat = Select(Eq(Max(ctx.Uniform(1), ctx.Literal(1, 2)), ctx.Literal(1, 2)),
                       ctx.Uniform(0), ctx.Uniform(0) + ctx.Uniform(1));
    REQUIRE_FALSE(Invert(flat, ctx.Parameter("y")));
}

TEST_CASE("a point in the unit ball: radius and direction, volume density 3 / (4 pi)",
          "[symbolic][invert]") {
    Context ctx;
    Expr r = Pow(ctx.Uniform(0), Rational(1, 3));
    Expr z = 1 - 2 * ctx.Uniform(1);
    Expr rho = Sqrt(1 - z * z);
    Expr phi = 2 * ctx.Pi() * ctx.Uniform(2);
    Expr ball = r * MakeVector({rho * Cos(phi), rho * Sin(phi), z});
    Expr x = ctx.Parameter("x", Shape::Vector(3));
    Result<PdfForm> pdf = DerivePdf(ball, x);
    REQUIRE(pdf);
    CHECK(pdf->density.measure == Measure::Volume);
    CHECK(ToString(pdf->density.factor) == "3 / (4 * pi)");
    CheckRoundTrip(ball, x, {}, {}, {"scaled-unit-vector", "polar-pair", "single-unknown"});
}

TEST_CASE("inverting a refraction about a sampled half vector", "[symbolic][invert]") {
    Context ctx;
    Expr wo = ctx.Parameter("wo", Shape::Vector(3), true);
    Expr eta = ctx.Parameter("eta");
    Expr c = Pow(ctx.Uniform(0), Rational(1, 5));
    Expr sn = Sqrt(1 - c * c);
    Expr phi = 2 * ctx.Pi() * ctx.Uniform(1);
    Expr h = MakeVector({sn * Cos(phi), sn * Sin(phi), c});
    Expr d = Dot(wo, h);
    // Snell's law with relative index eta < 1: no total internal reflection.
    Expr wt = -eta * wo + (eta * d - Sqrt(1 - eta * eta * (1 - d * d))) * h;
    Bindings b;
    b.parameters["wo"] = Value::Vector({0.48, 0.6, 0.64});
    b.parameters["eta"] = Value::Scalar(0.7);
    CheckRoundTrip(wt, ctx.Parameter("x", Shape::Vector(3)), b, {},
                   {"scaled-unit-vector", "polar-pair"});
}
