// The strategy passes of lower/pipeline.h that `explain` and `compile` share: a checked strategy
// lowered to the symbolic engine (lower-strategy), its user-supplied inverse verified (or an
// inverse derived) and its pdf formed (derive-density), with every failure reported as a
// diagnostic at its source.
#pragma once

#include "frontend/ast.h"
#include "frontend/diagnostics.h"
#include "lower/strategy_kernel.h"
#include "lower/strategy_lowering.h"
#include "sema/module_loader.h"
#include "symbolic/pdf.h"

#include <optional>
#include <vector>

namespace aether::lower {

struct DerivedStrategy {
    const frontend::StrategyItem* item = nullptr;
    lower::LoweredStrategy lowered;
    symbolic::Expr point; // the parameter standing for the query point of pdf and inverse
    // forms[b]: the pdf of branch b's continuous map (without its choices' probability).
    std::vector<symbolic::PdfForm> forms;
    // For a vertex strategy, environments[b]: the pdf of branch b's ray direction, the density
    // of the vertex at infinity where the ray reaches no surface.
    std::vector<symbolic::PdfForm> environments;
    // The choices' probability times the density at a sample is the pdf there
    // (lower::IsOneToOne).
    bool oneToOne = false;
};

// Reports the reason to `diags` and returns nothing when the strategy cannot be derived.
std::optional<DerivedStrategy>
DeriveStrategy(const frontend::StrategyItem& strategy, const sema::LoadedModule& module,
               const sema::Semantics& semantics, symbolic::Context& ctx, lower::SourceMap& map,
               frontend::DiagnosticEngine& diags,
               const symbolic::GuardTolerance& tolerance = symbolic::GuardTolerance::Double());

// The strategy passes, in order, for a back end: DeriveStrategy, then the strategy as a kernel
// (lower/strategy_kernel.h) with its name, "file:line" and signature as written. Reports to
// `diags` and returns nothing when the strategy cannot be derived.
std::optional<StrategyKernel>
DeriveKernel(const frontend::StrategyItem& strategy, const sema::LoadedModule& module,
             const sema::Semantics& semantics, symbolic::Context& ctx, SourceMap& map,
             frontend::DiagnosticEngine& diags,
             const symbolic::GuardTolerance& tolerance = symbolic::GuardTolerance::Double());

} // namespace aether::lower
