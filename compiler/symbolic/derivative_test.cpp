#include "symbolic/context.h"
#include "symbolic/derivative.h"
#include "symbolic/evaluate.h"
#include "symbolic/ops.h"
#include "symbolic/printer.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <functional>
#include <random>

using namespace aether::symbolic;

namespace {

struct Case {
    const char* name;
    std::function<Expr(Context&)> build; // a scalar function of u0, u1 (and the parameter v)
    double lo = 0.05;                    // u0 and u1 are drawn from [lo, hi]
    double hi = 0.95;
};

// Fourth-order central difference (Richardson-extrapolated), step h: truncation error is
// O(h^4 f^(5)) ~ 1e-12 and rounding O(eps / h) ~ 1e-13 for the smooth functions below, so a
// correct derivative agrees far inside the 1e-6 tolerance while a wrong one (a dropped factor
// or sign) misses it by orders of magnitude.
double CentralDifference(Expr f, Bindings b, std::size_t which) {
    const double h = 1e-3;
    const double x = b.uniforms[which];
    auto at = [&](double t) {
        b.uniforms[which] = x + t;
        return EvaluateScalar(f, b);
    };
    return (8 * (at(h) - at(-h)) - (at(2 * h) - at(-2 * h))) / (12 * h);
}

} // namespace

TEST_CASE("derivatives match central finite differences at 100 random points", "[symbolic]") {
    const std::vector<Case> cases = {
        {"polynomial",
         [](Context& c) { return c.Uniform(0) * c.Uniform(0) * c.Uniform(1) - 3 * c.Uniform(1); }},
        {"quotient",
         [](Context& c) { return (c.Uniform(0) + 1) / (c.Uniform(1) * c.Uniform(0) + 2); }},
        {"constant power",
         [](Context& c) { return Pow(c.Uniform(0) + c.Uniform(1), c.Literal(-5, 3)); }},
        {"variable exponent",
         [](Context& c) { return Pow(c.Uniform(0) + 1, c.Uniform(1) * c.Uniform(0)); }},
        {"sqrt", [](Context& c) { return Sqrt(1 - c.Uniform(0) * c.Uniform(1)); }},
        {"exp log", [](Context& c) { return Exp(c.Uniform(0) * Log(c.Uniform(1))); }},
        {"expm1 log1p",
         [](Context& c) { return Expm1(c.Uniform(0) * Log1p(c.Uniform(1) - c.Uniform(0) / 2)); }},
        {"sin cos",
         [](Context& c) {
             return Sin(2 * c.Pi() * c.Uniform(1)) * Cos(c.Uniform(0) * c.Uniform(1));
         }},
        {"tan", [](Context& c) { return Tan(c.Uniform(0) * c.Uniform(1)); }},
        {"asin", [](Context& c) { return Asin(c.Uniform(0) * c.Uniform(1)); }},
        {"acos", [](Context& c) { return Acos(2 * c.Uniform(0) - 1) * c.Uniform(1); }, 0.1, 0.9},
        {"atan", [](Context& c) { return Atan(5 * c.Uniform(0) - c.Uniform(1)); }},
        {"atan2",
         [](Context& c) {
             return Atan2(c.Uniform(0) - c.Uniform(1) / 2, c.Uniform(1) - c.Uniform(0) / 3);
         }},
        {"abs", [](Context& c) { return Abs(c.Uniform(0) - 2) * c.Uniform(1); }},
        {"sign", [](Context& c) { return Sign(c.Uniform(0) + 1) * c.Uniform(1); }},
        {"min max",
         [](Context& c) {
             return Min(c.Uniform(0), c.Literal(2))
                    + Max(c.Uniform(1), c.Literal(-1)) * c.Uniform(0);
         }},
        {"select",
         [](Context& c) {
             return Select(Lt(c.Literal(-1), c.Uniform(0)), Sin(c.Uniform(0)), Cos(c.Uniform(1)));
         }},
        {"dot normalize",
         [](Context& c) {
             Expr v = c.Parameter("v", Shape::Vector(3));
             Expr w = MakeVector({c.Uniform(0), c.Uniform(1) * c.Uniform(0), 1 + c.Uniform(1)});
             return Dot(Normalize(w), v) + Length(Cross(w, v));
         }},
        {"frame",
         [](Context& c) {
             Expr f = c.Parameter("f", Shape::Matrix(3));
             Expr w =
                 MakeVector({Cos(c.Uniform(0)), Sin(c.Uniform(0)) * c.Uniform(1), c.Uniform(1)});
             return Index(ToLocal(f, ToWorld(f, w)), 1) + Index(Index(MakeMatrix({w, w, w}), 2), 0);
         }},
    };
    std::mt19937_64 rng(20261213);
    for (const Case& c : cases) {
        Context ctx;
        Expr f = c.build(ctx);
        Expr d[2] = {Differentiate(f, ctx.Uniform(0)), Differentiate(f, ctx.Uniform(1))};
        std::uniform_real_distribution<double> dist(c.lo, c.hi);
        std::uniform_real_distribution<double> param(-1, 1);
        double worst = 0;
        for (int i = 0; i < 100; ++i) {
            Bindings b;
            b.uniforms = {dist(rng), dist(rng)};
            b.parameters["v"] = Value::Vector({param(rng), param(rng), param(rng)});
            b.parameters["f"] = Value{Shape::Matrix(3),
                                      {param(rng), param(rng), param(rng), param(rng), param(rng),
                                       param(rng), param(rng), param(rng), param(rng)}};
            for (std::size_t k = 0; k < 2; ++k) {
                const double exact = EvaluateScalar(d[k], b);
                const double fd = CentralDifference(f, b, k);
                // Relative error, against 1 where the derivative itself is near 0.
                worst = std::max(worst, std::fabs(exact - fd) / std::max(1.0, std::fabs(exact)));
            }
        }
        INFO(c.name << ": " << ToString(d[0]));
        CHECK(worst < 1e-6);
    }
}

TEST_CASE("derivatives of independent expressions are zero without being built", "[symbolic]") {
    Context ctx;
    Expr f = Sin(ctx.Uniform(1)) * ctx.Parameter("a");
    CHECK(IsZero(Differentiate(f, ctx.Uniform(0))));
    CHECK(ToString(Differentiate(f, ctx.Parameter("a"))) == "sin(u1)");
    CHECK(ToString(Differentiate(ctx.Uniform(0) * ctx.Uniform(1), ctx.Uniform(1))) == "u0");
    CHECK_THROWS_AS(Differentiate(f, ctx.Pi()), std::invalid_argument);
}
