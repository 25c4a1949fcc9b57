#include "frontend/ast_dump.h"
#include "frontend/lexer.h"
#include "frontend/parser.h"

#include <catch2/catch.hpp>

#include <sstream>
#include <string>
#include <vector>

using namespace aether::frontend;

namespace {

struct Parsed {
    std::string dump;
    std::vector<DiagnosticKind> errors;
    size_t items = 0;
};

Parsed ParseText(const std::string& text) {
    SourceManager sm;
    DiagnosticEngine diags(0);
    const SourceFile& f = sm.AddFile("t.aeth", text);
    const auto tokens = Lex(f, diags);
    const Module m = Parse(f, tokens, diags);
    std::ostringstream out;
    DumpAst(m, f, out);
    Parsed p{out.str(), {}, m.items.size()};
    for (const Diagnostic& d : diags.Diagnostics()) {
        p.errors.push_back(d.kind);
    }
    return p;
}

// The dump of `fn f() { return EXPR; }`, from the expression's line on.
std::string DumpExpression(const std::string& expr) {
    const Parsed p = ParseText("fn f() {\nreturn " + expr + ";\n}");
    REQUIRE(p.errors.empty());
    const size_t at = p.dump.find("ReturnStmt");
    return p.dump.substr(p.dump.find('\n', at) + 1);
}

using D = DiagnosticKind;

} // namespace

TEST_CASE("binary operators follow their precedence and associativity", "[frontend][parser]") {
    CHECK(DumpExpression("a - b - c * d")
          == "        BinaryExpr <2:8> -\n"
             "          BinaryExpr <2:8> -\n"
             "            NameExpr <2:8> a\n"
             "            NameExpr <2:12> b\n"
             "          BinaryExpr <2:16> *\n"
             "            NameExpr <2:16> c\n"
             "            NameExpr <2:20> d\n");
    CHECK(DumpExpression("!a || b && c < -d").find("BinaryExpr <2:8> ||") != std::string::npos);
}

TEST_CASE("generic arguments are read only before a call", "[frontend][parser]") {
    CHECK(DumpExpression("combine<power>(x, y)").find("CallExpr <2:8> <power>")
          != std::string::npos);
    CHECK(DumpExpression("a < b").find("BinaryExpr <2:8> <") != std::string::npos);
}

TEST_CASE("comparisons do not chain", "[frontend][parser]") {
    CHECK(ParseText("fn f() { return a < b < c; }").errors == std::vector<D>{D::ChainedComparison});
    CHECK(ParseText("fn f() { return (a < b) == c; }").errors.empty());
}

TEST_CASE("each broken statement is reported and the rest still parses", "[frontend][parser]") {
    const Parsed p = ParseText("fn f() {\n let a = ;\n let b = 1\n let c = 2;\n}\n"
                               "strategy s() -> float { return 1; }");
    CHECK(p.errors == std::vector<D>{D::ExpectedExpression, D::ExpectedToken});
    CHECK(p.items == 2);
}

TEST_CASE("a broken item does not hide the next one", "[frontend][parser]") {
    const Parsed p = ParseText("strategy (x) { }\nfn g() {}\nstruct S { a: int, a: float }");
    CHECK(p.errors == std::vector<D>{D::ExpectedIdentifier});
    CHECK(p.items == 2);
}

TEST_CASE("deep nesting is one diagnostic, not a stack overflow", "[frontend][parser]") {
    const std::string deep = "fn f() { return " + std::string(100000, '(') + "1"
                             + std::string(100000, ')') + "; }\nfn g() {}";
    const Parsed p = ParseText(deep);
    CHECK(p.errors == std::vector<D>{D::NestingTooDeep});
    CHECK(p.items == 1); // g survives
    const Parsed unary = ParseText("fn f() { return " + std::string(100000, '-') + "1; }");
    CHECK(unary.errors == std::vector<D>{D::NestingTooDeep});
}

TEST_CASE("long operator chains are bounded by the expression depth", "[frontend][parser]") {
    std::string sum = "1";
    for (int i = 0; i < 5000; ++i) {
        sum += " + 1";
    }
    CHECK(ParseText("fn f() { return " + sum + "; }").errors == std::vector<D>{D::NestingTooDeep});
    std::string ok = "1";
    for (int i = 0; i < 500; ++i) {
        ok += " + 1";
    }
    CHECK(ParseText("fn f() { return " + ok + "; }").errors.empty());
}

TEST_CASE("if-expressions need else, and blocks may end in a value", "[frontend][parser]") {
    CHECK(ParseText("fn f() -> float { let x = if c { 1 } else if d { 2 } else { 3 }; x }")
              .errors.empty());
    CHECK(ParseText("fn f() { let x = if c { 1 }; }").errors
          == std::vector<D>{D::IfExpressionWithoutElse});
}

TEST_CASE("assignments need a place on their left", "[frontend][parser]") {
    CHECK(ParseText("fn f() { x = 1; v.y += 2; a[0] *= 3; }").errors.empty());
    CHECK(ParseText("fn f() { f(x) = 1; }").errors == std::vector<D>{D::InvalidAssignmentTarget});
}
