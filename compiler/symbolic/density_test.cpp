#include "symbolic/context.h"
#include "symbolic/cost.h"
#include "symbolic/density.h"
#include "symbolic/evaluate.h"
#include "symbolic/ops.h"
#include "symbolic/printer.h"

#include <catch2/catch.hpp>

#include <chrono>
#include <cmath>
#include <numbers>
#include <random>

using namespace aether::symbolic;

namespace {

constexpr double kPi = std::numbers::pi;

Expr CosineHemisphere(Context& ctx) {
    Expr u0 = ctx.Uniform(0);
    Expr phi = 2 * ctx.Pi() * ctx.Uniform(1);
    Expr r = Sqrt(u0);
    return MakeVector({r * Cos(phi), r * Sin(phi), Sqrt(1 - u0)});
}

Expr UniformSphere(Context& ctx) {
    Expr z = 1 - 2 * ctx.Uniform(0);
    Expr r = Sqrt(1 - z * z);
    Expr phi = 2 * ctx.Pi() * ctx.Uniform(1);
    return MakeVector({r * Cos(phi), r * Sin(phi), z});
}

Expr UniformTriangle(Context& ctx) {
    Expr v0 = ctx.Parameter("v0", Shape::Vector(3));
    Expr v1 = ctx.Parameter("v1", Shape::Vector(3));
    Expr v2 = ctx.Parameter("v2", Shape::Vector(3));
    Expr s = Sqrt(ctx.Uniform(0));
    return v0 + (1 - s) * (v1 - v0) + (ctx.Uniform(1) * s) * (v2 - v0);
}

Bindings TriangleBindings() {
    Bindings b;
    b.parameters["v0"] = Value::Vector({0.5, -1, 2});
    b.parameters["v1"] = Value::Vector({2, 0.25, 1});
    b.parameters["v2"] = Value::Vector({-1, 1, 3});
    return b;
}

// 1/sqrt(det(J^T J)) from a numerical Jacobian (central differences, h = 1e-6: error ~1e-10
// relative for these smooth maps), independent of everything symbolic.
double NumericDensity(Expr output, Bindings b) {
    double col[2][3];
    for (int j = 0; j < 2; ++j) {
        const double h = 1e-6;
        const double x = b.uniforms[static_cast<std::size_t>(j)];
        b.uniforms[static_cast<std::size_t>(j)] = x + h;
        const Value plus = Evaluate(output, b);
        b.uniforms[static_cast<std::size_t>(j)] = x - h;
        const Value minus = Evaluate(output, b);
        b.uniforms[static_cast<std::size_t>(j)] = x;
        for (int i = 0; i < 3; ++i) {
            col[j][i] = (plus[i] - minus[i]) / (2 * h);
        }
    }
    auto dot = [&](int a, int c) {
        return col[a][0] * col[c][0] + col[a][1] * col[c][1] + col[a][2] * col[c][2];
    };
    return 1 / std::sqrt(dot(0, 0) * dot(1, 1) - dot(0, 1) * dot(0, 1));
}

void CheckAgainstNumeric(Expr output, const Density& d, Bindings b) {
    std::mt19937_64 rng(11);
    std::uniform_real_distribution<double> u(0.02, 0.98);
    for (int i = 0; i < 100; ++i) {
        b.uniforms = {u(rng), u(rng)};
        const double numeric = NumericDensity(output, b);
        // Finite differences with h = 1e-6 carry ~1e-9 relative error; 1e-6 leaves margin.
        CHECK(EvaluateScalar(d.atSample, b) == Approx(numeric).epsilon(1e-6));
    }
}

} // namespace

TEST_CASE("the cosine-hemisphere density simplifies to z / pi", "[symbolic][density]") {
    Context ctx;
    Expr out = CosineHemisphere(ctx);
    Expr x = ctx.Parameter("x", Shape::Vector(3));
    const auto start = std::chrono::steady_clock::now();
    Result<Density> d = DeriveDensity(out, x);
    const auto elapsed = std::chrono::steady_clock::now() - start;
    REQUIRE(d);
    CHECK(ToString(d->factor) == "x[2] / pi");
    CHECK(ToString(d->atSample) == "sqrt(1 - u0) / pi");
    CHECK(d->measure == Measure::SolidAngle);
    CHECK(OperationCount(d->factor) == 1); // the textbook cos(theta) / pi: one division
    CheckAgainstNumeric(out, *d, {});
    // Deriving a strategy takes milliseconds (generous bound for a loaded test machine).
    CHECK(std::chrono::duration<double>(elapsed).count() < 0.25);
}

TEST_CASE("the uniform-sphere density simplifies to 1 / (4 pi)", "[symbolic][density]") {
    Context ctx;
    Expr out = UniformSphere(ctx);
    Result<Density> d = DeriveDensity(out, ctx.Parameter("x", Shape::Vector(3)));
    REQUIRE(d);
    CHECK(ToString(d->factor) == "1 / (4 * pi)");
    CHECK(d->measure == Measure::SolidAngle);
    CheckAgainstNumeric(out, *d, {});
}

TEST_CASE("the uniform-triangle density is one over the area", "[symbolic][density]") {
    Context ctx;
    Expr out = UniformTriangle(ctx);
    Result<Density> d = DeriveDensity(out, ctx.Parameter("x", Shape::Vector(3)));
    REQUIRE(d);
    INFO(ToString(d->factor));
    CHECK(IsConstant(d->factor));
    CHECK(ToString(d->factor) == "2 / sqrt(dot(cross(v1 - v0, v2 - v0), cross(v1 - v0, v2 - v0)))");
    CHECK(d->measure == Measure::Area);
    const Bindings b = TriangleBindings();
    // Area of the triangle (0.5,-1,2), (2,0.25,1), (-1,1,3): half the cross product's length.
    const double e1[3] = {1.5, 1.25, -1};
    const double e2[3] = {-1.5, 2, 1};
    const double c[3] = {e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2],
                         e1[0] * e2[1] - e1[1] * e2[0]};
    const double area = 0.5 * std::sqrt(c[0] * c[0] + c[1] * c[1] + c[2] * c[2]);
    CHECK(EvaluateScalar(d->factor, b) == Approx(1 / area).epsilon(1e-12));
    CheckAgainstNumeric(out, *d, b);
}

TEST_CASE("a square map has density 1 / |det J|", "[symbolic][density]") {
    Context ctx;
    // The unit disk by polar coordinates: area density 1/pi.
    Expr r = Sqrt(ctx.Uniform(0));
    Expr phi = 2 * ctx.Pi() * ctx.Uniform(1);
    Result<Density> disk = DeriveDensity(MakeVector({r * Cos(phi), r * Sin(phi)}),
                                         ctx.Parameter("p", Shape::Vector(2)));
    REQUIRE(disk);
    CHECK(ToString(disk->factor) == "1 / pi");
    CHECK(disk->measure == Measure::Area);
    // An exponential distribution by inversion: t = -log(1 - u) / a has density a exp(-a t).
    Expr a = ctx.Parameter("a");
    Expr t = -Log(1 - ctx.Uniform(0)) / a;
    Result<Density> exp = DeriveDensity(t, ctx.Parameter("t"));
    REQUIRE(exp);
    Bindings b{{0.3}, {{"a", Value::Scalar(2.0)}, {"t", Value::Scalar(-std::log(0.7) / 2)}}};
    CHECK(EvaluateScalar(exp->atSample, b) == Approx(2 * 0.7));
    CHECK(DeriveDensity(ctx.Uniform(0) + ctx.Uniform(1), ctx.Parameter("t")).ok() == false);
}

TEST_CASE("a ray-plane hit has the direction's density times the geometry term",
          "[symbolic][density]") {
    Context ctx;
    Expr o = ctx.Parameter("o", Shape::Vector(3));
    Expr q = ctx.Parameter("q", Shape::Vector(3));
    Expr n = ctx.Parameter("n", Shape::Vector(3));
    Expr frame = ctx.Parameter("F", Shape::Matrix(3), true);
    Expr d = ToWorld(frame, CosineHemisphere(ctx));
    Expr hit = o + (Dot(q - o, n) / Dot(d, n)) * d;
    Expr x = ctx.Parameter("x", Shape::Vector(3));
    Result<Density> density = DeriveDensity(hit, x);
    REQUIRE(density);
    CHECK(ToString(density->pointFactor)
          == "abs(dot(n, x - o)) / (sqrt(dot(n, n)) * dot(x - o, x - o)^(3/2))");
    CHECK(ToString(density->factor) == "sqrt(1 - u0) / pi");
    // Against the Gram determinant of the whole map, numerically.
    Bindings b;
    b.parameters["o"] = Value::Vector({0.1, 0.2, -0.3});
    b.parameters["q"] = Value::Vector({0.4, -0.2, 2.0});
    b.parameters["n"] = Value::Vector({0.3, -0.2, 2.0});
    b.parameters["F"] = Value{Shape::Matrix(3), {1, 0, 0, 0, 0.6, 0.8, 0, -0.8, 0.6}};
    CheckAgainstNumeric(hit, *density, b);
    // The textbook form at one sample: p_w cos(theta') / r^2.
    b.uniforms = {0.3, 0.6};
    const Value p = Evaluate(hit, b);
    b.parameters["x"] = p;
    const Value dir = Evaluate(d, b);
    const double dn = dir[0] * 0.3 - dir[1] * 0.2 + dir[2] * 2.0;
    const double cosine = std::fabs(dn) / std::sqrt(0.09 + 0.04 + 4.0);
    const double r2 = std::pow(p[0] - 0.1, 2) + std::pow(p[1] - 0.2, 2) + std::pow(p[2] + 0.3, 2);
    CHECK(EvaluateScalar(density->factor * density->pointFactor, b)
          == Approx(std::sqrt(0.7) / kPi * cosine / r2).epsilon(1e-12));
}

TEST_CASE("a reflection about a sampled half vector divides by 4 |wo.h|", "[symbolic][density]") {
    Context ctx;
    Expr wo = ctx.Parameter("wo", Shape::Vector(3));
    Expr c = Pow(ctx.Uniform(0), Rational(1, 5)); // cos(theta_h) of a Phong-like lobe, n = 4
    Expr sn = Sqrt(1 - c * c);
    Expr phi = 2 * ctx.Pi() * ctx.Uniform(1);
    Expr h = MakeVector({sn * Cos(phi), sn * Sin(phi), c});
    Expr wi = -wo + 2 * Dot(wo, h) * h;
    Result<Density> d = DeriveDensity(wi, ctx.Parameter("x", Shape::Vector(3)));
    REQUIRE(d);
    // p_h = (n + 1) cos^n(theta_h) / (2 pi) with n = 4.
    CHECK(ToString(d->factor) == "5 * u0^(4/5) / (2 * pi)");
    CHECK(ToString(d->pointFactor)
          == "sqrt(dot(wo + x, wo + x)) / (4 * abs(dot(wo, wo + x)) * sqrt(dot(wo, wo)))");
    Bindings b;
    b.parameters["wo"] = Value::Vector({0.48, 0.6, 0.64});
    CheckAgainstNumeric(wi, *d, b);
}
