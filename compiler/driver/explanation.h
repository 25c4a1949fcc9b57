// What `explain` shows of a derived strategy — its sample, measure, density, inverse and pdf —
// as text, LaTeX or JSON. The language server's hover shows the text form.
#pragma once

#include "frontend/source_manager.h"
#include "lower/strategy_derivation.h"

#include <iosfwd>
#include <string>

namespace aether::driver {

enum class ExplanationFormat { Text, Latex, Json };

// "file:line" of the strategy, as explain prints it.
std::string StrategyLocation(const frontend::StrategyItem& strategy,
                             const frontend::SourceFile& file);

void WriteExplanation(const lower::DerivedStrategy& derived, const std::string& location,
                      ExplanationFormat format, std::ostream& out);

} // namespace aether::driver
