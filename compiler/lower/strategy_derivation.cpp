#include "lower/strategy_derivation.h"

#include "lower/derivation.h"
#include "symbolic/printer.h"

#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

namespace aether::lower {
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

std::optional<DerivedStrategy>
DeriveStrategy(const frontend::StrategyItem& strategy, const sema::LoadedModule& module,
               const sema::Semantics& semantics, symbolic::Context& ctx, lower::SourceMap& map,
               frontend::DiagnosticEngine& diags, const symbolic::GuardTolerance& tolerance) {
    auto lowered = lower::LowerStrategy(strategy, module, semantics, ctx, map);
    if (const auto* failure = std::get_if<lower::LoweringError>(&lowered)) {
        diags.Report(frontend::DiagnosticKind::NotLowerable, failure->range, failure->message);
        return std::nullopt;
    }
    DerivedStrategy result{&strategy, std::get<lower::LoweredStrategy>(lowered), {}, {}, {}};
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
        auto inverse = lower::LowerInverse(strategy, module, semantics, result.point,
                                           s.uniformCount, ctx, map);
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
                symbolic::DerivePdf(branch.output, result.point, tolerance, Accepted(branch));
            if (!derived) {
                CannotDerive(strategy, derived.error(), map, diags);
                return std::nullopt;
            }
            // Where a vertex strategy's ray reaches nothing, its vertex is at infinity in the
            // ray's direction, of that direction's density.
            if (branch.cast) {
                auto environment = symbolic::DerivePdf(branch.cast->direction, result.point,
                                                       tolerance, branch.accepted);
                if (!environment) {
                    CannotDerive(strategy, environment.error(), map, diags);
                    return std::nullopt;
                }
                result.environments.push_back(*environment);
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

namespace {

// The signature as written: the strategy's source text up to its body, on one line.
std::string Declaration(const frontend::StrategyItem& s, const frontend::SourceFile& file) {
    const std::string_view text =
        file.Text().substr(s.range.begin.offset, s.body->range.begin.offset - s.range.begin.offset);
    std::string d;
    for (const char c : text) {
        d += c == '\n' || c == '\r' || c == '\t' ? ' ' : c;
    }
    while (!d.empty() && d.back() == ' ') {
        d.pop_back();
    }
    return d;
}

} // namespace

std::optional<StrategyKernel> DeriveKernel(const frontend::StrategyItem& strategy,
                                           const sema::LoadedModule& module,
                                           const sema::Semantics& semantics, symbolic::Context& ctx,
                                           SourceMap& map, frontend::DiagnosticEngine& diags,
                                           const symbolic::GuardTolerance& tolerance) {
    std::optional<DerivedStrategy> derived =
        DeriveStrategy(strategy, module, semantics, ctx, map, diags, tolerance);
    if (!derived) {
        return std::nullopt;
    }
    const auto at = module.file->Position(strategy.range.begin.offset);
    StrategyKernel k;
    k.name = strategy.name.name;
    k.location = std::filesystem::path(module.file->Name()).filename().string() + ":"
                 + std::to_string(at.line);
    k.declaration = Declaration(strategy, *module.file);
    k.uniformCount = derived->lowered.uniformCount;
    k.parameters = derived->lowered.parameters;
    k.tables = derived->lowered.tables;
    k.point = derived->point;
    for (std::size_t b = 0; b < derived->forms.size(); ++b) {
        const LoweredBranch& branch = derived->lowered.branches[b];
        KernelBranch kb;
        for (const DiscreteChoice& c : branch.choices) {
            kb.choices.push_back({c.dimension, c.weights, c.outcome});
        }
        for (const TableWarp& w : branch.warps) {
            kb.warps.push_back({w.table, w.dimension, w.count});
        }
        kb.probability = ChoiceProbability(branch, ctx);
        kb.output = branch.output;
        kb.dimensions = branch.dimensions;
        kb.accepted = Accepted(branch);
        kb.form = derived->forms[b];
        kb.cast = branch.cast;
        if (branch.cast) {
            kb.environment = derived->environments.at(b);
        }
        k.branches.push_back(std::move(kb));
    }
    k.oneToOne = derived->oneToOne;
    k.vertex = derived->lowered.vertex;
    return k;
}

} // namespace aether::lower
