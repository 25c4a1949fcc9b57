#include "frontend/diagnostic_printer.h"
#include "frontend/diagnostics.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <sstream>
#include <string_view>
#include <vector>

using namespace aether::frontend;

namespace {

SourceRange Range(const SourceFile& f, uint32_t begin, uint32_t end) {
    return {SourceLoc{f.Id(), begin}, end};
}

} // namespace

TEST_CASE("every diagnostic code is unique and well formed", "[frontend][diagnostics]") {
    std::vector<std::string_view> codes;
#define DIAGNOSTIC(name, code, severity) codes.push_back(code);
#include "frontend/diagnostic_codes.def"
#undef DIAGNOSTIC
    std::sort(codes.begin(), codes.end());
    CHECK(std::adjacent_find(codes.begin(), codes.end()) == codes.end());
    for (std::string_view code : codes) {
        CHECK(code.size() == 5);
        CHECK(code[0] == 'E');
    }
}

TEST_CASE("text diagnostics show the line, a caret and the range", "[frontend][diagnostics]") {
    SourceManager sm;
    const SourceFile& f = sm.AddFile("a.aeth", "let x = foo(1)\n\tlet y = 2;\n");
    DiagnosticEngine diags;
    diags.Report(DiagnosticKind::ExpectedExpression, Range(f, 8, 14), "bad call");
    diags.Report(DiagnosticKind::ExpectedToken, Range(f, 20, 21), "tab before")
        .notes.push_back({Range(f, 0, 3), "related"});
    std::ostringstream out;
    PrintText(diags.Diagnostics(), sm, {}, out);
    CHECK(out.str()
          == "a.aeth:1:9: error: bad call [E0202]\n"
             "let x = foo(1)\n"
             "        ^~~~~~\n"
             "a.aeth:2:6: error: tab before [E0201]\n"
             "\tlet y = 2;\n"
             "\t    ^\n"
             "a.aeth:1:1: note: related\n"
             "let x = foo(1)\n"
             "^~~\n");
}

TEST_CASE("the error limit stops after N errors with a note", "[frontend][diagnostics]") {
    SourceManager sm;
    const SourceFile& f = sm.AddFile("a.aeth", "x");
    DiagnosticEngine diags(2);
    diags.Report(DiagnosticKind::InvalidCharacter, Range(f, 0, 1), "one");
    CHECK_FALSE(diags.LimitReached());
    diags.Report(DiagnosticKind::MisplacedDocComment, Range(f, 0, 1), "a warning does not count");
    diags.Report(DiagnosticKind::InvalidCharacter, Range(f, 0, 1), "two");
    CHECK(diags.LimitReached());
    diags.Report(DiagnosticKind::InvalidCharacter, Range(f, 0, 1), "three").notes.push_back({});
    CHECK(diags.ErrorCount() == 2);
    REQUIRE(diags.Diagnostics().size() == 4);
    CHECK(diags.Diagnostics().back().kind == DiagnosticKind::TooManyErrors);
}

TEST_CASE("JSON diagnostics escape user text", "[frontend][diagnostics]") {
    SourceManager sm;
    const SourceFile& f = sm.AddFile("dir/\"q\".aeth", "ab\ncd");
    DiagnosticEngine diags;
    diags.Report(DiagnosticKind::InvalidCharacter, Range(f, 3, 5), "bad \"\\\xff\" byte");
    std::ostringstream out;
    PrintJson(diags.Diagnostics(), sm, out);
    CHECK(out.str()
          == "{\"diagnostics\": [\n"
             "  {\"severity\": \"error\", \"code\": \"E0101\", \"file\": "
             "\"dir/\\\"q\\\".aeth\", \"line\": 2, \"column\": 1, \"end_line\": 2, "
             "\"end_column\": 3, \"message\": \"bad \\\"\\\\\\u00ff\\\" byte\", "
             "\"notes\": []}\n"
             "]}\n");
}

TEST_CASE("colour is added only when asked for", "[frontend][diagnostics]") {
    SourceManager sm;
    const SourceFile& f = sm.AddFile("a.aeth", "x");
    DiagnosticEngine diags;
    diags.Report(DiagnosticKind::InvalidCharacter, Range(f, 0, 1), "bad");
    std::ostringstream plain, colored;
    PrintText(diags.Diagnostics(), sm, {false}, plain);
    PrintText(diags.Diagnostics(), sm, {true}, colored);
    CHECK(plain.str().find('\x1b') == std::string::npos);
    CHECK_THAT(colored.str(), Catch::Matchers::Contains("\x1b[1;31merror"));
}
