#include "lower/strategy_lowering.h"
#include "sema/check.h"
#include "symbolic/pdf.h"
#include "symbolic/printer.h"

#include <catch2/catch.hpp>

#include <string>

using namespace aether;

namespace {

struct Lowered {
    frontend::SourceManager sources;
    frontend::DiagnosticEngine diags;
    sema::Program program;
    sema::Semantics semantics;
    symbolic::Context ctx;
    lower::SourceMap map;
    std::variant<lower::LoweredStrategy, lower::LoweringError> result;
};

// Checks `text` (which must be free of errors) and lowers its strategy `name`.
void Lower(Lowered& l, const std::string& text, const std::string& name) {
    l.program = sema::LoadSource("test.aeth", text, l.sources, l.diags);
    l.semantics = sema::CheckProgram(l.program, l.diags);
    REQUIRE(l.diags.ErrorCount() == 0);
    for (const auto& item : l.program.modules[0]->ast.items) {
        if (const auto* s = item->As<frontend::StrategyItem>(); s && s->name.name == name) {
            l.result = lower::LowerStrategy(*s, *l.program.modules[0], l.semantics, l.ctx, l.map);
            return;
        }
    }
    FAIL("no strategy " << name);
}

} // namespace

TEST_CASE("the cosine hemisphere lowers to its map and derives cos / pi", "[lower]") {
    Lowered l;
    Lower(l,
          "strategy cosine() -> vec3 {\n"
          "    let u = uniform2();\n"
          "    let r = sqrt(u.x);\n"
          "    let phi = 2 * pi * u.y;\n"
          "    return vec3(r * cos(phi), r * sin(phi), sqrt(1 - u.x));\n"
          "}\n",
          "cosine");
    const auto& s = std::get<lower::LoweredStrategy>(l.result);
    CHECK(s.uniformCount == 2);
    CHECK(symbolic::ToString(s.Output())
          == "vec3(sqrt(u0) * cos(2 * pi * u1), sqrt(u0) * sin(2 * pi * u1), sqrt(1 - u0))");
    const auto pdf =
        symbolic::DerivePdf(s.Output(), l.ctx.Parameter("x", symbolic::Shape::Vector(3)));
    REQUIRE(pdf);
    CHECK(symbolic::ToString(pdf->density.factor) == "x[2] / pi");
}

TEST_CASE("calls of strategies and functions are inlined with their own uniforms", "[lower]") {
    Lowered l;
    Lower(l,
          "fn half(x: float) -> float { return x / 2; }\n"
          "strategy line() -> float { return half(uniform()); }\n"
          "strategy pair() -> vec2 { return vec2(line(), line() + 0.25); }\n",
          "pair");
    const auto& s = std::get<lower::LoweredStrategy>(l.result);
    CHECK(s.uniformCount == 2);
    CHECK(symbolic::ToString(s.Output()) == "vec2(u0 / 2, 1/4 + u1 / 2)");
}

TEST_CASE("parameters become symbolic parameters of their shape", "[lower]") {
    Lowered l;
    Lower(l, "strategy scaled(r: float, c: vec2) -> vec2 { return c + r * uniform2(); }\n",
          "scaled");
    const auto& s = std::get<lower::LoweredStrategy>(l.result);
    REQUIRE(s.parameters.size() == 2);
    CHECK(s.parameters[1]->shape() == symbolic::Shape::Vector(2));
}

TEST_CASE("what lowering cannot handle is an error at its source", "[lower]") {
    Lowered l;
    const std::string text = "strategy stretch() -> vec2 { return uniform2() * vec2(1, 2); }\n";
    Lower(l, text, "stretch");
    const auto& e = std::get<lower::LoweringError>(l.result);
    CHECK(e.message == "componentwise products of vectors are not supported in strategies");
    CHECK(e.range.begin.offset == text.find("uniform2"));
}

TEST_CASE("a choice lowers to one branch per item, each with its own dimensions", "[lower]") {
    Lowered l;
    Lower(l,
          "strategy either(w: float) -> float {\n"
          "    let a = uniform();\n"
          "    return choose([a, 2 + uniform() * a], [w, 1 - w]);\n"
          "}\n",
          "either");
    const auto& s = std::get<lower::LoweredStrategy>(l.result);
    REQUIRE(s.branches.size() == 2);
    CHECK(s.uniformCount == 3); // a, the choice, and the second item's own uniform
    const lower::LoweredBranch& first = s.branches[0];
    REQUIRE(first.choices.size() == 1);
    CHECK(first.choices[0].dimension == 1);
    CHECK(first.choices[0].outcome == 0);
    CHECK(symbolic::ToString(first.output) == "u0");
    CHECK(first.dimensions == std::vector<int>{0});
    CHECK(symbolic::ToString(lower::ChoiceProbability(first, l.ctx)) == "w");
    const lower::LoweredBranch& second = s.branches[1];
    CHECK(second.choices[0].outcome == 1);
    // Dimensions 0 and 2, renumbered u0 and u1 for the engine.
    CHECK(second.dimensions == std::vector<int>{0, 2});
    CHECK(symbolic::ToString(second.output) == "2 + u0 * u1");
    CHECK(symbolic::ToString(lower::ChoiceProbability(second, l.ctx)) == "1 - w");
}

TEST_CASE("a choice on one side of a known condition is enumerated only there", "[lower]") {
    Lowered l;
    Lower(l,
          "strategy tree() -> float {\n"
          "    let first = choose([0, 1]);\n"
          "    return if first == 0 { uniform() } else { choose([uniform(), 1 + uniform()], [1, "
          "3]) };\n"
          "}\n",
          "tree");
    const auto& s = std::get<lower::LoweredStrategy>(l.result);
    REQUIRE(s.branches.size() == 3);
    CHECK(s.branches[0].choices.size() == 1);
    CHECK(s.branches[0].dimensions == std::vector<int>{1});
    REQUIRE(s.branches[2].choices.size() == 2);
    CHECK(s.branches[2].choices[1].dimension == 1);
    CHECK(s.branches[2].dimensions == std::vector<int>{2});
    CHECK(symbolic::ToString(lower::ChoiceProbability(s.branches[1], l.ctx)) == "1/8");
    CHECK(symbolic::ToString(lower::ChoiceProbability(s.branches[2], l.ctx)) == "3/8");
}

TEST_CASE("both sides of an unknown condition draw the same dimensions", "[lower]") {
    Lowered l;
    Lower(l,
          "strategy either(p: float) -> float {\n"
          "    return if p < 0.5 { uniform() } else { 1 - uniform() };\n"
          "}\n",
          "either");
    const auto& s = std::get<lower::LoweredStrategy>(l.result);
    CHECK(s.uniformCount == 1);
    CHECK(!s.HasChoices());
}

TEST_CASE("combinations of choices beyond the bound are an error", "[lower]") {
    Lowered l;
    std::string text = "strategy many() -> float {\n    return uniform()";
    for (int i = 0; i < 9; ++i) {
        text += " + choose([0, 1])"; // 2^9 = 512 combinations
    }
    text += ";\n}\n";
    Lower(l, text, "many");
    const auto& e = std::get<lower::LoweringError>(l.result);
    CHECK(e.message == "more than 256 combinations of discrete choices");
}

TEST_CASE("a frame's to_world and to_local lower to its matrix and transpose", "[lower]") {
    Lowered l;
    Lower(l,
          "strategy turned(frame: Frame) -> vec3 {\n"
          "    let u = uniform2();\n"
          "    let z = 1 - 2 * u.x;\n"
          "    let r = sqrt(1 - z * z);\n"
          "    let phi = 2 * pi * u.y;\n"
          "    return frame.to_world(vec3(r * cos(phi), r * sin(phi), z));\n"
          "}\n",
          "turned");
    const auto& s = std::get<lower::LoweredStrategy>(l.result);
    const auto pdf =
        symbolic::DerivePdf(s.Output(), l.ctx.Parameter("x", symbolic::Shape::Vector(3)));
    REQUIRE(pdf);
    CHECK(symbolic::ToString(pdf->density.factor) == "1 / (4 * pi)");
    Lowered b;
    Lower(b, "strategy back(frame: Frame) -> vec3 { return frame.to_local(uniform3()); }\n",
          "back");
    CHECK(symbolic::ToString(std::get<lower::LoweredStrategy>(b.result).Output())
          == "mul(transpose(frame), vec3(u0, u1, u2))");
}
