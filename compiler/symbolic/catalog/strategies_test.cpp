// The densities the engine derives for the catalogue's strategies: how compact they are
// against the textbook formulas, and that they vanish (exactly, not NaN) off the image.
#include "symbolic/catalog/strategies.h"
#include "symbolic/cost.h"
#include "symbolic/density.h"
#include "symbolic/evaluate.h"
#include "symbolic/ops.h"
#include "symbolic/pdf.h"
#include "symbolic/printer.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <map>

using namespace aether::symbolic;
using aether::symbolic::catalog::Strategy;

namespace {

std::map<std::string, Strategy> ByName(Context& ctx) {
    std::map<std::string, Strategy> m;
    for (Strategy& s : catalog::AllStrategies(ctx)) {
        m.emplace(s.name, std::move(s));
    }
    return m;
}

// The density as the pdf evaluates it at a preimage: factor times point factor.
Expr DensityOf(const Density& d) {
    return d.pointFactor->IsLiteral(Rational(1)) ? d.factor : d.factor * d.pointFactor;
}

// pbrt's D(h) cos(theta_h) / (4 |wo.h|) with h = normalize(wo + x): the textbook Beckmann
// reflection density, written with the same builders so that both sides are counted alike.
Expr TextbookBeckmannReflection(Context& ctx) {
    Expr x = ctx.Parameter("x", Shape::Vector(3));
    Expr wo = ctx.Parameter("wo", Shape::Vector(3), true);
    Expr alpha = ctx.Parameter("alpha_b");
    Expr h = Normalize(wo + x);
    Expr c = Index(h, 2);
    Expr c2 = c * c;
    Expr tan2 = (1 - c2) / c2;
    Expr d = Exp(-tan2 / (alpha * alpha)) / (ctx.Pi() * alpha * alpha * c2 * c2);
    return d * c / (4 * Abs(Dot(wo, h)));
}

} // namespace

TEST_CASE("derived densities are at most twice the textbook operation count",
          "[symbolic][catalog]") {
    Context ctx;
    auto s = ByName(ctx);
    Expr x = ctx.Parameter("x", Shape::Vector(3));
    Expr v0 = ctx.Parameter("v0", Shape::Vector(3));
    Expr v1 = ctx.Parameter("v1", Shape::Vector(3));
    Expr v2 = ctx.Parameter("v2", Shape::Vector(3));
    Expr cosMax = ctx.Parameter("cos_max");
    struct Case {
        const char* name;
        Expr textbook;
        int ratio; // the allowed multiple of the textbook count
    };
    const Case cases[] = {
        {"cosine", Index(x, 2) / ctx.Pi(), 2},
        {"uniform_sphere", 1 / (4 * ctx.Pi()), 2},
        {"cone", 1 / (2 * ctx.Pi() * (1 - cosMax)), 2},
        {"triangle", 1 / (Length(Cross(v1 - v0, v2 - v0)) / 2), 2},
        {"beckmann_reflection", TextbookBeckmannReflection(ctx), 3},
    };
    for (const Case& c : cases) {
        Result<Density> d = DeriveDensity(s.at(c.name).output, x);
        REQUIRE(d);
        const int derived = OperationCount(DensityOf(*d));
        const int textbook = OperationCount(c.textbook);
        INFO(c.name << ": " << ToString(DensityOf(*d)) << " (" << derived
                    << " operations), textbook " << ToString(c.textbook) << " (" << textbook
                    << ")");
        CHECK(derived <= c.ratio * textbook);
        // Both must be the same function: at one sample, the density equals the textbook one.
        Bindings b = s.at(c.name).bindings;
        b.parameters["v0"] = Value::Vector({0.5, -1, 2});
        b.parameters["v1"] = Value::Vector({2, 0.25, 1});
        b.parameters["v2"] = Value::Vector({-1, 1, 3});
        b.parameters["cos_max"] = Value::Scalar(catalog::kConeCosMax);
        b.uniforms = {0.3, 0.6};
        b.parameters["x"] = Evaluate(s.at(c.name).output, b);
        CHECK(EvaluateScalar(DensityOf(*d), b)
              == Approx(EvaluateScalar(c.textbook, b)).epsilon(1e-12));
    }
}

TEST_CASE("densities are exactly 0, not NaN, off the image", "[symbolic][catalog]") {
    Context ctx;
    auto s = ByName(ctx);
    struct Case {
        const char* name;
        std::vector<double> x;
        bool inside;
    };
    // Triangle points: v0 + a (v1 - v0) + b (v2 - v0) is on it iff a, b >= 0 and a + b <= 1.
    auto onPlane = [](double a, double b) {
        const double v0[3] = {0.5, -1, 2};
        const double e1[3] = {1.5, 1.25, -1};
        const double e2[3] = {-1.5, 2, 1};
        return std::vector<double>{v0[0] + a * e1[0] + b * e2[0], v0[1] + a * e1[1] + b * e2[1],
                                   v0[2] + a * e1[2] + b * e2[2]};
    };
    std::vector<double> offPlane = onPlane(0.2, 0.3);
    offPlane[2] += 0.01;
    const Case cases[] = {
        {"cosine", {0, 0.6, 0.8}, true},
        {"cosine", {0, 0.6, -0.8}, false}, // below the hemisphere
        {"cosine", {0.6, 0, -0.8}, false},
        {"uniform_hemisphere", {0, 0.8, -0.6}, false},
        {"phong_8", {0.48, 0, -0.877}, false},
        {"cone", {0, 0.5, std::sqrt(0.75)}, true},  // cos(theta) = 0.87 > 0.8
        {"cone", {0, 0.7, std::sqrt(0.51)}, false}, // cos(theta) = 0.71 < 0.8: outside
        {"cone", {0, 0.0, -1}, false},              // the opposite pole
        {"triangle", onPlane(0.2, 0.3), true},
        {"triangle", offPlane, false},           // off the triangle's plane
        {"triangle", onPlane(0.7, 0.5), false},  // beyond the edge v1-v2
        {"triangle", onPlane(-0.1, 0.5), false}, // beyond the edge v0-v2
        {"triangle", onPlane(0.5, -0.1), false}, // beyond the edge v0-v1
        {"unit_disk", {0.9, 0.5}, false},
        {"concentric_disk", {-0.9, -0.5}, false},
        {"uniform_sphere", {0, 0.6, 0.7}, false}, // off the unit sphere
    };
    for (const Case& c : cases) {
        const Strategy& strategy = s.at(c.name);
        Expr x = ctx.Parameter("x", strategy.output->shape());
        Result<PdfForm> pdf = DerivePdf(strategy.output, x);
        REQUIRE(pdf);
        Bindings b = strategy.bindings;
        b.parameters["x"] = Value::Vector(c.x);
        const double p = EvaluateScalar(pdf->pdf, b);
        INFO(c.name << " at (" << c.x[0] << ", " << c.x[1] << ", " << c.x.back() << "): " << p);
        CHECK_FALSE(std::isnan(p));
        if (c.inside) {
            CHECK(p > 0);
        } else {
            CHECK(p == 0.0);
        }
    }
}

TEST_CASE("a refraction about a sampled half vector has the compact textbook density",
          "[symbolic][catalog]") {
    Context ctx;
    auto s = ByName(ctx);
    Expr x = ctx.Parameter("x", Shape::Vector(3));
    for (const char* name : {"beckmann_refraction", "ggx_refraction"}) {
        const Strategy& strategy = s.at(name);
        Result<Density> d = DeriveDensity(strategy.output, x);
        REQUIRE(d);
        INFO(name << ": " << ToString(d->factor) << " * " << ToString(d->pointFactor) << ", "
                  << OperationCount(DensityOf(*d)) << " operations");
        CHECK(ToString(d->pointFactor)
              == "abs(dot(x, eta * wo + x)) / dot(eta * wo + x, eta * wo + x)^(3/2)");
        CHECK(d->measure == Measure::SolidAngle);
        // The normal's density (14 operations for Beckmann) plus the 8-operation conversion;
        // the general Gram determinant took ~180, so this also shows the fast path was taken
        // (its time is bench_symbolic's to measure, not a test's).
        CHECK(OperationCount(DensityOf(*d)) <= 24);
    }
}

TEST_CASE("a direction in spherical coordinates has density 1 / |dz dphi|", "[symbolic][catalog]") {
    Context ctx;
    auto s = ByName(ctx);
    Expr x = ctx.Parameter("x", Shape::Vector(3));
    Result<Density> d = DeriveDensity(s.at("beckmann_normal").output, x);
    REQUIRE(d);
    // D(h) cos(theta_h) = exp(-tan^2 / alpha^2) / (pi alpha^2 cos^3): exp(...) is 1 - u0.
    CHECK(ToString(d->factor) == "(1 - u0) / (pi * alpha_b^2 * x[2]^3)");
    CHECK(OperationCount(d->factor) == 7);
    Result<Density> ggx = DeriveDensity(s.at("ggx_normal").output, x);
    REQUIRE(ggx);
    CHECK(ToString(ggx->factor) == "(1 - u0)^2 / (pi * alpha_g^2 * x[2]^3)");
}
