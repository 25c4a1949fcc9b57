#include "symbolic/context.h"
#include "symbolic/ops.h"
#include "symbolic/printer.h"
#include "symbolic/substitute.h"

#include <catch2/catch.hpp>

using namespace aether::symbolic;

TEST_CASE("structurally equal expressions are one node", "[symbolic]") {
    Context ctx;
    Expr u0 = ctx.Uniform(0);
    Expr u1 = ctx.Uniform(1);
    CHECK(u0 + u1 == u1 + u0);
    CHECK(Sin(u0 * u1) == Sin(u1 * u0));
    CHECK((u0 + u1) + u0 == u0 + (u1 + u0));
    CHECK(u0 + u1 != u0 * u1);
    CHECK(ctx.Literal(2, 4) == ctx.Literal(1, 2));
    const std::size_t before = ctx.NodeCount();
    (void)Cos(u0 + u1);
    (void)Cos(u1 + u0);
    CHECK(ctx.NodeCount() == before + 1);
}

TEST_CASE("builders check shapes", "[symbolic]") {
    Context ctx;
    Expr v = ctx.Parameter("v", Shape::Vector(3));
    Expr w = ctx.Parameter("w", Shape::Vector(2));
    CHECK_THROWS_AS(v + w, std::invalid_argument);
    CHECK_THROWS_AS(Sin(v), std::invalid_argument);
    CHECK_THROWS_AS(v * v, std::invalid_argument);
    CHECK_THROWS_AS(Index(v, 3), std::invalid_argument);
    CHECK((ctx.Uniform(0) * v)->shape() == Shape::Vector(3));
    CHECK(Dot(v, v)->shape() == Shape::Scalar());
    CHECK(Lt(ctx.Uniform(0), ctx.Pi())->shape().IsBool());
}

TEST_CASE("the text form is infix with sugar restored", "[symbolic]") {
    Context ctx;
    Expr u0 = ctx.Uniform(0);
    Expr u1 = ctx.Uniform(1);
    Expr x = ctx.Parameter("x", Shape::Vector(3));
    CHECK(ToString(2 * ctx.Pi() * u1) == "2 * pi * u1");
    CHECK(ToString(1 - u0) == "1 - u0");
    CHECK(ToString(Sqrt(1 - u0)) == "sqrt(1 - u0)");
    CHECK(ToString(Index(x, 2) / ctx.Pi()) == "x[2] / pi");
    CHECK(ToString(u0 / (2 * ctx.Pi())) == "u0 / (2 * pi)");
    CHECK(ToString(Pow(u0 + u1, ctx.Literal(3))) == "(u0 + u1)^3");
    CHECK(ToString(Mul(ctx.Literal(3, 2), u0)) == "3 * u0 / 2");
    CHECK(ToString(-u0) == "-u0");
    CHECK(ToString(u0 / (1 - u1)) == "u0 / (1 - u1)");
    CHECK(ToString(Select(Lt(u0, u1), Atan2(u0, u1), Abs(u0)))
          == "select(u0 < u1, atan2(u0, u1), abs(u0))");
    CHECK(ToString(Normalize(x)) == "x / sqrt(dot(x, x))");
    CHECK(ToString(And(Le(ctx.Literal(0), u0), Not(Eq(u0, u1)))) == "0 <= u0 && !(u0 == u1)");
}

TEST_CASE("substitution replaces by identity and keeps untouched nodes", "[symbolic]") {
    Context ctx;
    Expr u0 = ctx.Uniform(0);
    Expr u1 = ctx.Uniform(1);
    Expr e = Sin(u0) + Cos(u1);
    CHECK(Substitute(e, {{u0, u1}}) == Sin(u1) + Cos(u1));
    CHECK(Substitute(e, {{ctx.Pi(), u1}}) == e);
}

TEST_CASE("source tags are side data that the first caller sets", "[symbolic]") {
    Context ctx;
    Expr e = Sin(ctx.Uniform(0));
    CHECK_FALSE(ctx.SourceTagOf(e));
    ctx.SetSourceTag(e, 42);
    ctx.SetSourceTag(e, 7);
    CHECK(ctx.SourceTagOf(e) == 42);
}
