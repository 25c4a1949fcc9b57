// libFuzzer target over the whole front end: lexing, parsing, semantic analysis (declarations,
// names and the rules of bodies), and the rendering of diagnostics and of the syntax tree.
// Any crash, sanitizer report, leak or timeout is a bug; diagnostics are the expected outcome
// of most inputs. Imports are not followed: the input is one module.
#include "frontend/ast_dump.h"
#include "frontend/diagnostic_printer.h"
#include "frontend/lexer.h"
#include "frontend/parser.h"
#include "sema/check.h"

#include <cstddef>
#include <cstdint>
#include <memory>
#include <sstream>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    using namespace aether;
    frontend::SourceManager sources;
    frontend::DiagnosticEngine diags(100);
    sema::Program program;
    auto module = std::make_unique<sema::LoadedModule>();
    module->name = "fuzz";
    module->file =
        &sources.AddFile("fuzz.aeth", std::string(reinterpret_cast<const char*>(data), size));
    module->tokens = frontend::Lex(*module->file, diags);
    module->ast = frontend::Parse(*module->file, module->tokens, diags);
    module->imports.assign(module->ast.imports.size(), nullptr);
    program.modules.push_back(std::move(module));
    program.rootCount = 1;
    sema::CheckProgram(program, diags);
    std::ostringstream sink;
    frontend::PrintText(diags.Diagnostics(), sources, {}, sink);
    frontend::PrintJson(diags.Diagnostics(), sources, sink);
    frontend::DumpAst(program.modules[0]->ast, *program.modules[0]->file, sink);
    return 0;
}
