#include "driver/command.h"
#include "driver/explanation.h"
#include "driver/module_search_path.h"
#include "driver/terminal.h"
#include "frontend/diagnostic_printer.h"
#include "lower/strategy_derivation.h"
#include "sema/check.h"
#include "sema/module_loader.h"
#include "symbolic/trace.h"

#include <algorithm>
#include <optional>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

namespace aether::driver {

namespace {

// The trace by step, each rule, pattern or matcher once with how often it applied, in the
// order it first did.
void WriteTrace(const symbolic::DerivationTrace& trace, std::ostream& out) {
    out << "trace:\n";
    std::vector<std::string> phases;
    for (const symbolic::TraceStep& s : trace.Steps()) {
        if (std::find(phases.begin(), phases.end(), s.phase) == phases.end()) {
            phases.push_back(s.phase);
        }
    }
    for (const std::string& phase : phases) {
        out << "  " << phase << ":\n";
        std::vector<std::pair<const symbolic::TraceStep*, int>> seen;
        for (const symbolic::TraceStep& s : trace.Steps()) {
            if (s.phase != phase) {
                continue;
            }
            const auto it = std::find_if(seen.begin(), seen.end(), [&](const auto& e) {
                return e.first->kind == s.kind && e.first->name == s.name;
            });
            if (it == seen.end()) {
                seen.push_back({&s, 1});
            } else {
                ++it->second;
            }
        }
        for (const auto& [step, count] : seen) {
            std::string kind = symbolic::Name(step->kind);
            kind.resize(8, ' ');
            out << "    " << kind << step->name;
            if (count > 1) {
                out << " (" << count << "x)";
            }
            out << "\n";
        }
    }
}

} // namespace

ExitCode RunExplain(const ExplainOptions& opts, std::ostream& out, std::ostream& err) {
    frontend::SourceManager sources;
    frontend::DiagnosticEngine diags;
    auto finish = [&](ExitCode code) {
        frontend::PrintText(diags.Diagnostics(), sources, {UseColorOnStderr()}, err);
        return code;
    };
    const sema::LoadOptions load{ModuleSearchPath(opts.includeDirs), {}, true, {}};
    const sema::Program program = sema::LoadProgram({opts.file}, load, sources, diags);
    const sema::Semantics semantics = sema::CheckProgram(program, diags);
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

    if (opts.trace && opts.format != "text") {
        err << "aethc explain: error: --trace lists its steps in the text format only\n";
        return ExitCode::UserError;
    }
    symbolic::Context ctx;
    lower::SourceMap map;
    symbolic::DerivationTrace trace;
    std::optional<symbolic::TraceScope> tracing;
    if (opts.trace) {
        tracing.emplace(trace);
        symbolic::TracePhase("sample");
    }
    const std::optional<lower::DerivedStrategy> derived =
        lower::DeriveStrategy(*strategy, module, semantics, ctx, map, diags);
    tracing.reset();
    if (!derived) {
        return finish(ExitCode::UserError);
    }
    const ExplanationFormat format = opts.format == "latex"  ? ExplanationFormat::Latex
                                     : opts.format == "json" ? ExplanationFormat::Json
                                                             : ExplanationFormat::Text;
    WriteExplanation(*derived, StrategyLocation(*strategy, *module.file), format, out);
    if (opts.trace) {
        WriteTrace(trace, out);
    }
    return finish(ExitCode::Success); // warnings, if any, still go to stderr
}

} // namespace aether::driver
