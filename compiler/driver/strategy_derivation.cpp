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

void CannotDerive(const frontend::StrategyItem& strategy, const symbolic::DerivationError& e,
                  const lower::SourceMap& map, frontend::DiagnosticEngine& diags) {
    const frontend::SourceRange at = e.tag ? map.Range(*e.tag) : strategy.name.range;
    frontend::Diagnostic& d = diags.Report(
        frontend::DiagnosticKind::CannotDerive, at,
        "cannot derive the density of '" + strategy.name.name + "': " + e.message
            + (e.subexpression ? " (in " + symbolic::ToString(e.subexpression) + ")" : ""));
    d.notes.push_back({strategy.name.range,
                       "an 'inverse (x: T) { ... }' block after the strategy's body can "
                       "supply the inverse"});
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
    result.point = ctx.Parameter(PointName(strategy), s.branches.front().output->shape());
    if (strategy.inverseBody) {
        if (s.HasChoices()) {
            diags.Report(frontend::DiagnosticKind::NotLowerable, strategy.inverseBody->range,
                         "an inverse block is for strategies without discrete choices; the "
                         "compiler inverts each branch of a choice on its own");
            return std::nullopt;
        }
        if (int(s.branches.front().dimensions.size()) != s.uniformCount) {
            diags.Report(frontend::DiagnosticKind::NotLowerable, strategy.inverseBody->range,
                         "the strategy draws uniforms its value does not use, which its inverse "
                         "cannot return");
            return std::nullopt;
        }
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
        auto derived = lower::PdfWithInverse(s.Output(), result.point, u, tolerance,
                                             s.branches.front().accepted);
        if (!derived) {
            CannotDerive(strategy, derived.error(), map, diags);
            return std::nullopt;
        }
        result.forms.push_back(*derived);
    } else {
        for (const lower::LoweredBranch& branch : s.branches) {
            if (branch.dimensions.empty() && !branch.choices.empty()) {
                diags.Report(frontend::DiagnosticKind::CannotDerive, branch.choices.back().range,
                             "this choice gives '" + strategy.name.name
                                 + "' a value that no uniform varies: a discrete distribution, "
                                   "which has probabilities but no density");
                return std::nullopt;
            }
            auto derived =
                symbolic::DerivePdf(branch.output, result.point, tolerance, branch.accepted);
            if (!derived) {
                CannotDerive(strategy, derived.error(), map, diags);
                return std::nullopt;
            }
            const symbolic::PdfForm& first = result.forms.empty() ? *derived : result.forms.front();
            const lower::LoweredBranch& a = s.branches.front();
            if (derived->density.measure != first.density.measure
                || a.dimensions.size() != branch.dimensions.size()) {
                diags.Report(frontend::DiagnosticKind::CannotDerive,
                             branch.choices.empty() ? strategy.name.range
                                                    : branch.choices.back().range,
                             "the branches of '" + strategy.name.name
                                 + "' have densities in different measures (their values vary "
                                   "with "
                                 + std::to_string(a.dimensions.size()) + " and "
                                 + std::to_string(branch.dimensions.size())
                                 + " uniforms): a mixture of them has no density");
                return std::nullopt;
            }
            result.forms.push_back(*derived);
        }
    }
    result.oneToOne = lower::IsOneToOne(result.lowered, result.point, result.forms);
    return result;
}

} // namespace aether::driver
