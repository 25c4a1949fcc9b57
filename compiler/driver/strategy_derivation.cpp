#include "driver/strategy_derivation.h"

#include "lower/derivation.h"
#include "symbolic/printer.h"

#include <cstdio>
#include <string>
#include <vector>

namespace aether::driver {
namespace {

std::string Tuple(const std::vector<double>& values) {
    std::string s = "(";
    for (size_t i = 0; i < values.size(); ++i) {
        char buffer[32];
        std::snprintf(buffer, sizeof buffer, "%.6g", values[i]);
        s += (i ? ", " : "") + std::string(buffer);
    }
    return s + ")";
}

// The name of the query point: x, unless a parameter of the strategy is called x.
std::string PointName(const frontend::StrategyItem& s) {
    std::string name = "x";
    for (bool clash = true; clash;) {
        clash = false;
        for (const frontend::Parameter& p : s.signature.parameters) {
            if (p.name.name == name) {
                name += "_";
                clash = true;
            }
        }
    }
    return name;
}

} // namespace

std::optional<DerivedStrategy> DeriveStrategy(const frontend::StrategyItem& strategy,
                                              const sema::LoadedModule& module,
                                              symbolic::Context& ctx, lower::SourceMap& map,
                                              frontend::DiagnosticEngine& diags,
                                              const symbolic::GuardTolerance& tolerance) {
    auto lowered = lower::LowerStrategy(strategy, module, ctx, map);
    if (const auto* failure = std::get_if<lower::LoweringError>(&lowered)) {
        diags.Report(frontend::DiagnosticKind::NotLowerable, failure->range, failure->message);
        return std::nullopt;
    }
    DerivedStrategy result{&strategy, std::get<lower::LoweredStrategy>(lowered), {}, {}};
    const lower::LoweredStrategy& s = result.lowered;
    result.point = ctx.Parameter(PointName(strategy), s.output->shape());
    std::optional<symbolic::Result<symbolic::PdfForm>> derived;
    if (strategy.inverseBody) {
        auto inverse =
            lower::LowerInverse(strategy, module, result.point, s.uniformCount, ctx, map);
        if (const auto* failure = std::get_if<lower::LoweringError>(&inverse)) {
            diags.Report(frontend::DiagnosticKind::NotLowerable, failure->range, failure->message);
            return std::nullopt;
        }
        const auto& u = std::get<std::vector<symbolic::Expr>>(inverse);
        if (const auto bad = lower::VerifyInverse(s, result.point, u)) {
            diags.Report(frontend::DiagnosticKind::InverseMismatch, strategy.inverseBody->range,
                         "the inverse does not undo the strategy: at u = " + Tuple(bad->u)
                             + " it gives " + Tuple(bad->back));
            return std::nullopt;
        }
        derived.emplace(lower::PdfWithInverse(s.output, result.point, u, tolerance));
    } else {
        derived.emplace(symbolic::DerivePdf(s.output, result.point, tolerance));
    }
    if (!*derived) {
        const symbolic::DerivationError& e = derived->error();
        const frontend::SourceRange at = e.tag ? map.Range(*e.tag) : strategy.name.range;
        frontend::Diagnostic& d = diags.Report(
            frontend::DiagnosticKind::CannotDerive, at,
            "cannot derive the density of '" + strategy.name.name + "': " + e.message
                + (e.subexpression ? " (in " + symbolic::ToString(e.subexpression) + ")" : ""));
        d.notes.push_back({strategy.name.range,
                           "an 'inverse (x: T) { ... }' block after the strategy's body can "
                           "supply the inverse"});
        return std::nullopt;
    }
    result.form = **derived;
    result.oneToOne = lower::IsOneToOne(result.lowered, result.point, result.form);
    return result;
}

} // namespace aether::driver
