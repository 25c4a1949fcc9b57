#include "driver/command.h"
#include "driver/explanation.h"
#include "driver/module_search_path.h"
#include "driver/strategy_derivation.h"
#include "driver/terminal.h"
#include "frontend/diagnostic_printer.h"
#include "sema/check.h"
#include "sema/module_loader.h"

#include <optional>
#include <ostream>
#include <string>
#include <vector>

namespace aether::driver {

ExitCode RunExplain(const ExplainOptions& opts, std::ostream& out, std::ostream& err) {
    frontend::SourceManager sources;
    frontend::DiagnosticEngine diags;
    auto finish = [&](ExitCode code) {
        frontend::PrintText(diags.Diagnostics(), sources, {UseColorOnStderr()}, err);
        return code;
    };
    const sema::LoadOptions load{ModuleSearchPath(opts.includeDirs), {}, true, {}};
    const sema::Program program = sema::LoadProgram({opts.file}, load, sources, diags);
    sema::CheckProgram(program, diags);
    if (diags.ErrorCount() > 0 || program.rootCount == 0) {
        return finish(ExitCode::UserError);
    }
    const sema::LoadedModule& module = *program.modules[0];
    const frontend::StrategyItem* strategy = nullptr;
    std::string available;
    for (const auto& item : module.ast.items) {
        if (const auto* s = item->As<frontend::StrategyItem>()) {
            available += (available.empty() ? "" : ", ") + s->name.name;
            if (s->name.name == opts.strategy) {
                strategy = s;
            }
        }
    }
    if (!strategy) {
        diags.ReportGlobal(frontend::DiagnosticKind::NoSuchStrategy,
                           "'" + opts.file + "' defines no strategy '" + opts.strategy + "'"
                               + (available.empty() ? "" : " (its strategies: " + available + ")"));
        return finish(ExitCode::UserError);
    }

    symbolic::Context ctx;
    lower::SourceMap map;
    const std::optional<DerivedStrategy> derived =
        DeriveStrategy(*strategy, module, ctx, map, diags);
    if (!derived) {
        return finish(ExitCode::UserError);
    }
    const ExplanationFormat format = opts.format == "latex"  ? ExplanationFormat::Latex
                                     : opts.format == "json" ? ExplanationFormat::Json
                                                             : ExplanationFormat::Text;
    WriteExplanation(*derived, StrategyLocation(*strategy, *module.file), format, out);
    return finish(ExitCode::Success); // warnings, if any, still go to stderr
}

} // namespace aether::driver
