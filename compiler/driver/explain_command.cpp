#include "driver/command.h"
#include "driver/explanation.h"
#include "driver/module_search_path.h"
#include "driver/strategy_derivation.h"
#include "driver/terminal.h"
#include "frontend/diagnostic_printer.h"
#include "sema/check.h"
#include "sema/module_loader.h"

#include <CLI/CLI.hpp>

#include <memory>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

namespace aether::driver {

namespace {

struct ExplainOptions {
    std::string file;
    std::vector<std::string> includeDirs;
    std::string strategy;
    std::string format = "text";
};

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

} // namespace

Subcommand AddExplainCommand(CLI::App& aethc) {
    auto opts = std::make_shared<ExplainOptions>();
    CLI::App* cmd = aethc.add_subcommand(
        "explain", "Show what aethc derives for a strategy: its inverse, Jacobian and density");
    cmd->add_option("file", opts->file, ".aeth module that defines the strategy")->required();
    cmd->add_option("--strategy", opts->strategy, "Name of the strategy to explain")
        ->required()
        ->type_name("NAME");
    cmd->add_option("-I", opts->includeDirs,
                    "Search DIR for imported modules (before the standard library)")
        ->type_name("DIR");
    cmd->add_option("--format", opts->format, "Output as text, latex or json")
        ->check(CLI::IsMember({"text", "latex", "json"}))
        ->capture_default_str();
    return {cmd,
            [opts](std::ostream& out, std::ostream& err) { return RunExplain(*opts, out, err); }};
}

} // namespace aether::driver
