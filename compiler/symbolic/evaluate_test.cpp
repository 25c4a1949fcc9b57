#include "symbolic/context.h"
#include "symbolic/evaluate.h"
#include "symbolic/ops.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

using namespace aether::symbolic;

TEST_CASE("evaluation follows cmath for scalar functions", "[symbolic]") {
    Context ctx;
    Expr u0 = ctx.Uniform(0);
    Expr u1 = ctx.Uniform(1);
    const Bindings b{{0.3, 0.7}, {}};
    CHECK(EvaluateScalar(2 * ctx.Pi() * u1, b) == Approx(2 * std::numbers::pi * 0.7));
    CHECK(EvaluateScalar(Sqrt(1 - u0), b) == Approx(std::sqrt(0.7)));
    CHECK(EvaluateScalar(Atan2(u0 - u1, u0), b) == Approx(std::atan2(-0.4, 0.3)));
    CHECK(EvaluateScalar(Pow(u0, u1), b) == Approx(std::pow(0.3, 0.7)));
    CHECK(EvaluateScalar(Tan(u0) + Asin(u0) + Acos(u1) + Atan(u0), b)
          == Approx(std::tan(0.3) + std::asin(0.3) + std::acos(0.7) + std::atan(0.3)));
    CHECK(EvaluateScalar(Sign(u0 - u1) * Abs(u0 - u1), b) == Approx(-0.4));
    CHECK(EvaluateScalar(Clamp(u0, ctx.Literal(1, 2), ctx.Literal(1)), b) == 0.5);
    CHECK(std::isnan(EvaluateScalar(Sqrt(u0 - u1), b)));
}

TEST_CASE("select evaluates only the side its condition picks", "[symbolic]") {
    Context ctx;
    Expr u0 = ctx.Uniform(0);
    Expr guarded = Select(Lt(ctx.Literal(0), u0), Log(u0), ctx.Literal(0));
    CHECK(EvaluateScalar(guarded, Bindings{{-1.0}, {}}) == 0.0);
    CHECK(EvaluateScalar(guarded, Bindings{{1.0}, {}}) == 0.0);
    CHECK(EvaluateScalar(Select(Or(Lt(u0, ctx.Literal(0)), Not(Lt(u0, ctx.Literal(2)))),
                                ctx.Literal(1), ctx.Literal(2)),
                         Bindings{{1.0}, {}})
          == 2.0);
}

TEST_CASE("vector and matrix operations evaluate componentwise", "[symbolic]") {
    Context ctx;
    Expr a = ctx.Parameter("a", Shape::Vector(3));
    Expr b = ctx.Parameter("b", Shape::Vector(3));
    Expr f = ctx.Parameter("f", Shape::Matrix(3));
    Bindings bind;
    bind.parameters["a"] = Value::Vector({1, 2, 3});
    bind.parameters["b"] = Value::Vector({-1, 0, 2});
    Value frame{Shape::Matrix(3), {0, 1, 0, 0, 0, 1, 1, 0, 0}};
    bind.parameters["f"] = frame;
    CHECK(EvaluateScalar(Dot(a, b), bind) == 5.0);
    const Value c = Evaluate(Cross(a, b), bind);
    CHECK((c[0] == 4.0 && c[1] == -5.0 && c[2] == 2.0));
    const Value w = Evaluate(ToWorld(f, a), bind);
    CHECK((w[0] == 3.0 && w[1] == 1.0 && w[2] == 2.0));
    bind.parameters["w"] = w;
    const Value l = Evaluate(ToLocal(f, ctx.Parameter("w", Shape::Vector(3))), bind);
    CHECK((l[0] == 1.0 && l[1] == 2.0 && l[2] == 3.0));
    CHECK(EvaluateScalar(Length(MakeVector({ctx.Literal(3), ctx.Literal(4)})), bind) == 5.0);
    CHECK(EvaluateScalar(Index(Index(f, 2), 0), bind) == 1.0);
    CHECK(EvaluateScalar(Index(Normalize(b), 2), bind) == Approx(2 / std::sqrt(5.0)));
}

TEST_CASE("float evaluation rounds inputs and operations to single precision", "[symbolic]") {
    Context ctx;
    Expr u0 = ctx.Uniform(0);
    const Bindings b{{0.1}, {}};
    // 1 - (1 - u) loses the low bits of u in float that double keeps.
    const float lost = EvaluateScalarFloat(1 - (1 - u0 + ctx.Literal(0)), b);
    CHECK(lost == 1.0f - (1.0f - 0.1f));
    CHECK(static_cast<double>(lost) != EvaluateScalar(1 - (1 - u0), b));
    CHECK(EvaluateScalarFloat(Sqrt(u0) * ctx.Pi(), b) == std::pow(0.1f, 0.5f) * 3.14159265f);
}
