// libFuzzer target over the whole front end: lexing, parsing, semantic analysis (declarations,
// names, types and the rules of bodies), and the rendering of diagnostics and of the syntax
// tree. Any crash, sanitizer report, leak or timeout is a bug; diagnostics are the expected
// outcome of most inputs. The input is one module; imports are not followed.
#include "frontend/ast_dump.h"
#include "frontend/diagnostic_printer.h"
#include "sema/check.h"
#include "sema/module_loader.h"

#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    using namespace aether;
    frontend::SourceManager sources;
    frontend::DiagnosticEngine diags(100);
    const sema::Program program = sema::LoadSource(
        "fuzz.aeth", std::string(reinterpret_cast<const char*>(data), size), sources, diags);
    sema::CheckProgram(program, diags);
    std::ostringstream sink;
    frontend::PrintText(diags.Diagnostics(), sources, {}, sink);
    frontend::PrintJson(diags.Diagnostics(), sources, sink);
    frontend::DumpAst(program.modules[0]->ast, *program.modules[0]->file, sink);
    return 0;
}
