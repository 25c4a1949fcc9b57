// The LaTeX form of expressions, for `aethc explain --format latex`: the same structure and
// operand order as the text form (printer.h), typeset with \frac, \sqrt, subscripts for
// uniforms and components, and cases for selects.
#pragma once

#include "symbolic/expr.h"

#include <string>

namespace aether::symbolic {

std::string ToLatex(Expr e);

} // namespace aether::symbolic
