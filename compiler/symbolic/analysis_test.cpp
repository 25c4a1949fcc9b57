// Tests of the helpers behind the passes: range analysis, pattern matching, cost, linearisation.
#include "symbolic/context.h"
#include "symbolic/cost.h"
#include "symbolic/jacobian.h"
#include "symbolic/ops.h"
#include "symbolic/pattern.h"
#include "symbolic/printer.h"
#include "symbolic/range.h"

#include <catch2/catch.hpp>

#include <numbers>

using namespace aether::symbolic;

TEST_CASE("range analysis bounds expressions of uniforms", "[symbolic]") {
    Context ctx;
    Expr u = ctx.Uniform(0);
    RangeAnalysis r;
    CHECK(r.IsNonNegative(1 - u));
    CHECK_FALSE(r.IsPositive(1 - u));
    CHECK(r.IsPositive(1 + u * u));
    CHECK(r.IsNonNegative(Sqrt(ctx.Parameter("a"))));
    CHECK_FALSE(r.IsNonNegative(ctx.Parameter("a")));
    CHECK(r.IsNegative(-1 - Exp(u)));
    CHECK(r.Of(Acos(u)).hi == Approx(3.14159265));
    CHECK(r.Of(2 * ctx.Pi() * u).lo == 0.0);
    CHECK(r.IsNonNegative(
        Dot(ctx.Parameter("v", Shape::Vector(3)), ctx.Parameter("v", Shape::Vector(3)))));
}

TEST_CASE("range analysis bounds each side of a select where it is taken", "[symbolic]") {
    Context ctx;
    // The angle of (a, b) in [0, 2 pi): atan2 shifted by a turn where it is negative.
    Expr angle = Atan2(ctx.Parameter("b"), ctx.Parameter("a"));
    Expr wrapped = Select(Lt(angle, ctx.Literal(0)), angle + 2 * ctx.Pi(), angle);
    RangeAnalysis ranges;
    const Interval r = ranges.Of(wrapped);
    CHECK(r.lo == Approx(0.0).margin(1e-15));
    CHECK(r.hi == Approx(2 * std::numbers::pi));
    // Without the narrowing the first side alone would reach down to pi - pi = 0 and up to
    // 3 pi; the bound must not exceed one turn.
    CHECK(r.hi < 2 * std::numbers::pi + 1e-12);
}

TEST_CASE("patterns match sums and products modulo commutativity", "[symbolic]") {
    Context patterns;
    Expr x = patterns.Wild(0);
    Expr c = patterns.Wild(4, WildKind::Literal);
    Context ctx;
    Expr a = ctx.Parameter("a");
    Expr b = ctx.Parameter("b");
    Expr u = ctx.Uniform(0);
    // x + x inside a + u + a: matched, with u left over.
    PatternBindings bind;
    CHECK(Match(x + x, a + u + a, bind, true,
                [](PatternBindings& m) { return m.Rest().size() == 1; }));
    CHECK(bind.wild[0] == a);
    // c * x absorbs the other factors into x when nested.
    PatternBindings nested;
    CHECK(Match(Sin(c * x), Sin(3 * a * b), nested, false, [](PatternBindings&) { return true; }));
    CHECK(ToString(nested.wild[0]) == "a * b");
    CHECK(nested.wild[4]->IsLiteral(Rational(3)));
    // A literal wildcard does not match a parameter, and a repeated variable must agree.
    PatternBindings none;
    CHECK_FALSE(Match(c * x, a * b, none, false, [](PatternBindings&) { return true; }));
    CHECK_FALSE(Match(x + x, a + b, none, true, [](PatternBindings&) { return true; }));
    // The acceptor can reject a match and make the matcher look further.
    Expr y = patterns.Wild(1);
    PatternBindings second;
    CHECK(Match(x + y, a + b, second, true, [&](PatternBindings& m) { return m.wild[0] == b; }));
    CHECK(second.wild[1] == a);
}

TEST_CASE("the cost measure counts each shared node once", "[symbolic]") {
    Context ctx;
    Expr u = ctx.Uniform(0);
    Expr s = Sin(u);
    CHECK(Cost(s) == 20);
    CHECK(Cost(s * s + s) == 20 + 1 + 1);
    CHECK(OperationCount(u / ctx.Pi()) == 1);
    CHECK(OperationCount(Sqrt(1 - u)) == 3);
    CHECK(Cost(Dot(ctx.Parameter("v", Shape::Vector(3)), ctx.Parameter("w", Shape::Vector(3))))
          == 5);
}

TEST_CASE("linearisation finds constant directions", "[symbolic]") {
    Context ctx;
    Expr v0 = ctx.Parameter("v0", Shape::Vector(3));
    Expr v1 = ctx.Parameter("v1", Shape::Vector(3));
    Expr u = ctx.Uniform(0);
    std::vector<LinearTerm> t = Linearize(v0 + u * (v1 - v0));
    REQUIRE(t.size() == 2);
    CHECK(ToString(t[0].direction) == "v1 - v0");
    CHECK(ToString(t[0].coefficient) == "u0");
    CHECK(ToString(t[1].direction) == "v0");
    CHECK(IsConstant(t[1].coefficient));
    Expr f = ctx.Parameter("F", Shape::Matrix(3), true);
    std::vector<LinearTerm> frame = Linearize(ToWorld(f, MakeVector({u, u * u, ctx.Literal(1)})));
    REQUIRE(frame.size() == 3);
    CHECK(ToString(frame[1].direction) == "F[1]");
    CHECK(ToString(frame[1].coefficient) == "u0^2");
    CHECK(ToString(Determinant({{u, ctx.Literal(2)}, {ctx.Literal(3), u}})) == "u0 * u0 - 6");
}
