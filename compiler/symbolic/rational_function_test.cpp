#include "symbolic/context.h"
#include "symbolic/cost.h"
#include "symbolic/evaluate.h"
#include "symbolic/ops.h"
#include "symbolic/printer.h"
#include "symbolic/rational_function.h"

#include <catch2/catch.hpp>

using namespace aether::symbolic;

TEST_CASE("fractions are brought to a common denominator and cancelled", "[symbolic]") {
    Context ctx;
    Expr u = ctx.Uniform(0);
    Expr a = ctx.Parameter("a");
    Expr b = ctx.Parameter("b");
    CHECK(ToString(Together(1 / (4 * u) + 1 / (4 * (1 - u)))) == "1 / (4 * (u0 - u0^2))");
    CHECK(ToString(Together((1 / (4 * u) + 1 / (4 * (1 - u))) * 4 * u)) == "1 / (1 - u0)");
    // An exact polynomial quotient.
    CHECK(ToString(Together((a * a - b * b) / (a - b))) == "a + b");
    CHECK(ToString(Together((a * a - b * b) / (b - a))) == "-a - b");
    // Powers of one base add, fractional ones included.
    CHECK(ToString(Together(Sqrt(u) * Sqrt(u) / u)) == "1");
    CHECK(ToString(Together(Pow(u, Rational(8, 5)) / (Pow(u, Rational(8, 5)) - u * u)))
          == "1 / (1 - u0^(2/5))");
}

TEST_CASE("fractional powers split only over non-negative factors", "[symbolic]") {
    Context ctx;
    Expr u = ctx.Uniform(0);
    Expr a = ctx.Parameter("a");
    // u and 1 - u are provably non-negative, so sqrt(4u(1-u)) = 2 sqrt(u) sqrt(1-u).
    CHECK(ToString(Together(Sqrt(4 * u - 4 * u * u) / Sqrt(u))) == "2 * sqrt(1 - u0)");
    // a may be negative: sqrt(a^2 b) must not become a sqrt(b).
    Expr e = Together(Sqrt(a * a * u));
    Bindings bind{{0.25}, {{"a", Value::Scalar(-2.0)}}};
    CHECK(EvaluateScalar(e, bind) == Approx(1.0));
}

TEST_CASE("the rational form is kept only when it is cheaper", "[symbolic]") {
    Context ctx;
    Expr u = ctx.Uniform(0);
    Expr v = ctx.Uniform(1);
    Expr big = Pow(u + v + ctx.Parameter("a") + ctx.Parameter("b") + 1, ctx.Literal(8));
    CHECK(Together(big) == big); // the expansion would exceed the term limit
    Expr product = (u + 1) * (v + 1);
    CHECK(SimplifyFully(product) == product); // expanding it costs more
    CHECK(Cost(SimplifyFully(u / v + 1 / v)) <= Cost(u / v + 1 / v));
}
