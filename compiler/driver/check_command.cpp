#include "driver/command.h"
#include "frontend/ast_dump.h"
#include "frontend/diagnostic_printer.h"
#include "frontend/lexer.h"
#include "frontend/parser.h"
#include "frontend/source_reader.h"
#include "sema/declarations.h"

#include <CLI/CLI.hpp>
#include <unistd.h>

#include <cstdlib>
#include <memory>
#include <ostream>
#include <string>
#include <vector>

namespace aether::driver {

namespace {

struct CheckOptions {
    std::vector<std::string> files;
    std::vector<std::string> includeDirs;
    int errorLimit = 20;
    std::string diagnosticsFormat = "text";
    bool dumpAst = false;
};

// Colour only when stderr is a terminal and the user has not opted out (no-color.org).
bool UseColor() {
    return isatty(STDERR_FILENO) && std::getenv("NO_COLOR") == nullptr;
}

ExitCode RunCheck(const CheckOptions& opts, std::ostream& out, std::ostream& err) {
    frontend::SourceManager sources;
    frontend::DiagnosticEngine diags(uint32_t(opts.errorLimit));
    for (const std::string& path : opts.files) {
        if (diags.LimitReached()) {
            break;
        }
        const frontend::SourceFile* file = frontend::ReadSourceFile(path, sources, diags);
        if (!file) {
            continue;
        }
        const std::vector<frontend::Token> tokens = frontend::Lex(*file, diags);
        const frontend::Module module = frontend::Parse(*file, tokens, diags);
        sema::CheckDeclarations(module, diags);
        if (opts.dumpAst) {
            frontend::DumpAst(module, *file, out);
        }
    }
    if (opts.diagnosticsFormat == "json") {
        frontend::PrintJson(diags.Diagnostics(), sources, err);
    } else {
        frontend::PrintText(diags.Diagnostics(), sources, {UseColor()}, err);
    }
    return diags.ErrorCount() > 0 ? ExitCode::UserError : ExitCode::Success;
}

} // namespace

Subcommand AddCheckCommand(CLI::App& aethc) {
    auto opts = std::make_shared<CheckOptions>();
    CLI::App* cmd =
        aethc.add_subcommand("check", "Parse and check .aeth files; report diagnostics");
    cmd->add_option("files", opts->files, ".aeth files to check")->required();
    cmd->add_option("-I", opts->includeDirs, "Add DIR to the module search path")->type_name("DIR");
    cmd->add_option("--error-limit", opts->errorLimit, "Stop after N errors (0: no limit)")
        ->check(CLI::NonNegativeNumber)
        ->capture_default_str();
    cmd->add_option("--diagnostics-format", opts->diagnosticsFormat, "Diagnostics as text or json")
        ->check(CLI::IsMember({"text", "json"}))
        ->capture_default_str();
    cmd->add_flag("--dump-ast", opts->dumpAst, "Print the syntax tree of each file");
    return {cmd,
            [opts](std::ostream& out, std::ostream& err) { return RunCheck(*opts, out, err); }};
}

} // namespace aether::driver
