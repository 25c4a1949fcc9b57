#include "driver/command.h"
#include "driver/module_search_path.h"
#include "driver/terminal.h"
#include "frontend/ast_dump.h"
#include "frontend/diagnostic_printer.h"
#include "sema/check.h"
#include "sema/module_loader.h"

#include <CLI/CLI.hpp>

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
    bool parseOnly = false;
};

ExitCode RunCheck(const CheckOptions& opts, std::ostream& out, std::ostream& err) {
    frontend::SourceManager sources;
    frontend::DiagnosticEngine diags(uint32_t(opts.errorLimit));
    const sema::LoadOptions load{ModuleSearchPath(opts.includeDirs), {}, !opts.parseOnly, {}};
    const sema::Program program = sema::LoadProgram(opts.files, load, sources, diags);
    if (!opts.parseOnly) {
        sema::CheckProgram(program, diags);
    }
    if (opts.dumpAst) {
        for (size_t i = 0; i < program.rootCount; ++i) {
            frontend::DumpAst(program.modules[i]->ast, *program.modules[i]->file, out);
        }
    }
    if (opts.diagnosticsFormat == "json") {
        frontend::PrintJson(diags.Diagnostics(), sources, err);
    } else {
        frontend::PrintText(diags.Diagnostics(), sources, {UseColorOnStderr()}, err);
    }
    return diags.ErrorCount() > 0 ? ExitCode::UserError : ExitCode::Success;
}

} // namespace

Subcommand AddCheckCommand(CLI::App& aethc) {
    auto opts = std::make_shared<CheckOptions>();
    CLI::App* cmd =
        aethc.add_subcommand("check", "Parse and check .aeth files; report diagnostics");
    cmd->add_option("files", opts->files, ".aeth files to check")->required();
    cmd->add_option("-I", opts->includeDirs,
                    "Search DIR for imported modules (before the standard library)")
        ->type_name("DIR");
    cmd->add_option("--error-limit", opts->errorLimit, "Stop after N errors (0: no limit)")
        ->check(CLI::NonNegativeNumber)
        ->capture_default_str();
    cmd->add_option("--diagnostics-format", opts->diagnosticsFormat, "Diagnostics as text or json")
        ->check(CLI::IsMember({"text", "json"}))
        ->capture_default_str();
    cmd->add_flag("--dump-ast", opts->dumpAst, "Print the syntax tree of each file");
    cmd->add_flag("--parse-only", opts->parseOnly,
                  "Check the syntax only: no imports, names or semantic rules");
    return {cmd,
            [opts](std::ostream& out, std::ostream& err) { return RunCheck(*opts, out, err); }};
}

} // namespace aether::driver
