#include "driver/command.h"
#include "driver/module_search_path.h"
#include "driver/terminal.h"
#include "frontend/ast_dump.h"
#include "frontend/diagnostic_printer.h"
#include "sema/check.h"
#include "sema/module_loader.h"

#include <ostream>
#include <string>
#include <vector>

namespace aether::driver {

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

} // namespace aether::driver
