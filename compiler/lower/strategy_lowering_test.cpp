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
    symbolic::Context ctx;
    lower::SourceMap map;
    std::variant<lower::LoweredStrategy, lower::LoweringError> result;
};

// Checks `text` (which must be free of errors) and lowers its strategy `name`.
void Lower(Lowered& l, const std::string& text, const std::string& name) {
    l.program = sema::LoadSource("test.aeth", text, l.sources, l.diags);
    sema::CheckProgram(l.program, l.diags);
    REQUIRE(l.diags.ErrorCount() == 0);
    for (const auto& item : l.program.modules[0]->ast.items) {
        if (const auto* s = item->As<frontend::StrategyItem>(); s && s->name.name == name) {
            l.result = lower::LowerStrategy(*s, *l.program.modules[0], l.ctx, l.map);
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
    CHECK(symbolic::ToString(s.output)
          == "vec3(sqrt(u0) * cos(2 * pi * u1), sqrt(u0) * sin(2 * pi * u1), sqrt(1 - u0))");
    const auto pdf =
        symbolic::DerivePdf(s.output, l.ctx.Parameter("x", symbolic::Shape::Vector(3)));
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
    CHECK(symbolic::ToString(s.output) == "vec2(u0 / 2, 1/4 + u1 / 2)");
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
    const std::string text = "strategy pick() -> float { return choose([0.25, 0.5]); }\n";
    Lower(l, text, "pick");
    const auto& e = std::get<lower::LoweringError>(l.result);
    CHECK(e.message == "discrete choices are not lowered to the symbolic engine yet");
    CHECK(e.range.begin.offset == text.find("choose"));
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
        symbolic::DerivePdf(s.output, l.ctx.Parameter("x", symbolic::Shape::Vector(3)));
    REQUIRE(pdf);
    CHECK(symbolic::ToString(pdf->density.factor) == "1 / (4 * pi)");
    Lowered b;
    Lower(b, "strategy back(frame: Frame) -> vec3 { return frame.to_local(uniform3()); }\n",
          "back");
    CHECK(symbolic::ToString(std::get<lower::LoweredStrategy>(b.result).output)
          == "mul(transpose(frame), vec3(u0, u1, u2))");
}
