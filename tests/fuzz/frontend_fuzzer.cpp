// libFuzzer target over the whole front end: lexing, parsing, declaration checks, and the
// rendering of diagnostics and of the syntax tree. Any crash, sanitizer report, leak or
// timeout is a bug; diagnostics are the expected outcome of most inputs.
#include "frontend/ast_dump.h"
#include "frontend/diagnostic_printer.h"
#include "frontend/lexer.h"
#include "frontend/parser.h"
#include "sema/declarations.h"

#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    using namespace aether::frontend;
    SourceManager sources;
    DiagnosticEngine diags(100);
    const SourceFile& file =
        sources.AddFile("fuzz.aeth", std::string(reinterpret_cast<const char*>(data), size));
    const auto tokens = Lex(file, diags);
    const Module module = Parse(file, tokens, diags);
    aether::sema::CheckDeclarations(module, diags);
    std::ostringstream sink;
    PrintText(diags.Diagnostics(), sources, {}, sink);
    PrintJson(diags.Diagnostics(), sources, sink);
    DumpAst(module, file, sink);
    return 0;
}
