#include "codegen/cpp/expression_emitter.h"
#include "codegen/cpp/scalarize.h"
#include "symbolic/context.h"
#include "symbolic/ops.h"

#include <catch2/catch.hpp>

using namespace aether::codegen::cpp;
using namespace aether::symbolic;

namespace {

std::string EmitOne(Expr e, Precision precision = Precision::F32) {
    ExpressionEmitter emitter(precision);
    emitter.BindUniform(0, "u.x");
    emitter.BindUniform(1, "u.y");
    emitter.BindParameter("a", "a");
    emitter.BindParameter("v", "v");
    emitter.CountUses(e);
    const std::string value = emitter.Emit(e);
    return emitter.Statements() + "return " + value + ";";
}

} // namespace

TEST_CASE("literals are the shortest text that reads back as the value", "[codegen]") {
    CHECK(FloatLiteral(0.5, Precision::F32) == "0.5f");
    CHECK(FloatLiteral(2, Precision::F64) == "2.0");
    CHECK(FloatLiteral(1.0 / 3.0, Precision::F32) == "0.33333333f");
    CHECK(FloatLiteral(1.0 / 3.0, Precision::F64) == "0.3333333333333333");
    CHECK(FloatLiteral(1e-14, Precision::F64) == "1e-14");
}

TEST_CASE("operators follow C++ precedence with no redundant parentheses", "[codegen]") {
    Context ctx;
    Expr u0 = ctx.Uniform(0);
    Expr u1 = ctx.Uniform(1);
    CHECK(EmitOne(2 * ctx.Pi() * u1) == "return 2.0f * kPi * u.y;");
    CHECK(EmitOne(1 - u0) == "return 1.0f - u.x;");
    CHECK(EmitOne(u0 / (u1 + 1)) == "return u.x / (1.0f + u.y);");
    CHECK(EmitOne(Sqrt(1 - u0)) == "return SafeSqrt(1.0f - u.x);");
    CHECK(EmitOne(Select(Lt(u0, u1), u0, u1 * 2), Precision::F64)
          == "return u.x < u.y ? u.x : 2.0 * u.y;");
}

TEST_CASE("a subexpression used twice is one named temporary", "[codegen]") {
    Context ctx;
    Expr r = Sqrt(ctx.Uniform(0));
    Expr phi = 2 * ctx.Pi() * ctx.Uniform(1);
    CHECK(EmitOne(r * Cos(phi) + r * Sin(phi))
          == "    const Float t0 = SafeSqrt(u.x);\n"
             "    const Float t1 = 2.0f * kPi * u.y;\n"
             "return t0 * std::sin(t1) + t0 * std::cos(t1);");
}

TEST_CASE("squares multiply a computed-once base", "[codegen]") {
    Context ctx;
    CHECK(EmitOne(Pow(1 + ctx.Uniform(0), ctx.Literal(2)))
          == "    const Float t0 = 1.0f + u.x;\nreturn t0 * t0;");
}

TEST_CASE("vector expressions reach the emitter as components of their parameters", "[codegen]") {
    Context ctx;
    Expr v = ctx.Parameter("v", Shape::Vector(3));
    Scalarizer scalars;
    CHECK(EmitOne(scalars.Scalar(Dot(v, v))) == "return v.x * v.x + v.y * v.y + v.z * v.z;");
    Expr w = MakeVector({ctx.Uniform(0), ctx.Uniform(1), ctx.Parameter("a")});
    CHECK(EmitOne(scalars.Component(Cross(v, w), 0)) == "return a * v.y - u.y * v.z;");
}

TEST_CASE("a conjunction inside a disjunction is parenthesized, as -Wparentheses asks",
          "[codegen]") {
    Context ctx;
    Expr u0 = ctx.Uniform(0);
    Expr u1 = ctx.Uniform(1);
    const std::string text =
        EmitOne(Or(And(Lt(u0, u1), Lt(u1, ctx.Literal(1))), Lt(u0, ctx.Literal(0))));
    INFO(text);
    // Whichever order the canonical form puts the operands in, the && is inside parentheses.
    const auto open = text.find('('), conjunction = text.find("&&"), close = text.find(')');
    CHECK(open != std::string::npos);
    CHECK(open < conjunction);
    CHECK(conjunction < close);
    CHECK(text.find("||") != std::string::npos);
}
