#include "driver/strategy_derivation.h"

#include "lower/derivation.h"
#include "symbolic/evaluate.h"
#include "symbolic/printer.h"

#include <cmath>
#include <cstdio>
#include <random>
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

// Moderate, distinct parameter values: scalars 0.5, 0.6, ...; vectors that differ per
// parameter (so that triangle vertices are not all one point), normalised when declared unit;
// the identity for frames.
symbolic::Bindings ModerateParameters(const std::vector<symbolic::Expr>& parameters) {
    symbolic::Bindings b;
    for (std::size_t k = 0; k < parameters.size(); ++k) {
        const symbolic::Expr p = parameters[k];
        symbolic::Value v{p->shape(), {}};
        const int n = p->shape().Size();
        double norm2 = 0;
        for (int i = 0; i < n; ++i) {
            if (p->shape().IsMatrix()) {
                v[i] = i % (p->shape().rows + 1) == 0 ? 1.0 : 0.0;
            } else {
                v[i] = 0.3 + 0.1 * double(i) + ((std::size_t(i) + k) % 3 == 0 ? 0.6 : 0.0);
                norm2 += v[i] * v[i];
            }
        }
        if (p->shape().IsVector() && p->payload().orthonormal) {
            for (int i = 0; i < n; ++i) {
                v[i] /= std::sqrt(norm2);
            }
        }
        if (p->shape().IsScalar()) {
            v[0] = 0.5 + 0.1 * double(k);
        }
        b.parameters.emplace(p->name(), v);
    }
    return b;
}

bool IsOneToOne(const DerivedStrategy& d) {
    const lower::LoweredStrategy& s = d.lowered;
    if (d.form.inverse.preimages.size() == 1) {
        return true; // a sampled point's one candidate is its preimage
    }
    std::vector<symbolic::Expr> guards;
    for (const symbolic::Preimage& p : d.form.inverse.preimages) {
        guards.push_back(symbolic::ForwardGuard(s.output, d.point, p));
    }
    symbolic::Bindings b = ModerateParameters(s.parameters);
    std::mt19937_64 rng(20261213);
    // Away from the faces of the cube, where polar maps are singular and a point on a seam
    // may legitimately count twice.
    std::uniform_real_distribution<double> uniform(1e-3, 1 - 1e-3);
    for (int n = 0; n < 64; ++n) {
        b.uniforms.assign(std::size_t(s.uniformCount), 0.0);
        for (double& u : b.uniforms) {
            u = uniform(rng);
        }
        b.parameters.insert_or_assign(d.point->name(), symbolic::Evaluate(s.output, b));
        int valid = 0;
        for (symbolic::Expr g : guards) {
            valid += symbolic::EvaluateScalar(g, b) != 0;
        }
        if (valid != 1) {
            return false;
        }
    }
    return true;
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
        symbolic::Result<symbolic::Density> density =
            symbolic::DeriveDensity(s.output, result.point);
        if (density) {
            derived.emplace(symbolic::AssemblePdf(
                s.output, result.point, *density,
                symbolic::Inverse{{symbolic::Preimage{u}}, {"user-supplied"}}, tolerance));
        } else {
            derived.emplace(density.error());
        }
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
    result.oneToOne = IsOneToOne(result);
    return result;
}

} // namespace aether::driver
