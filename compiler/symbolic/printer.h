// The stable text form of expressions: infix, with the sugar the node set hides put back
// (a - b, a / b, sqrt(a)) and operands in canonical order. Tests compare against it, so a change
// here is a change of contract.
#pragma once

#include "symbolic/expr.h"

#include <iosfwd>
#include <string>

namespace aether::symbolic {

std::string ToString(Expr e);
std::ostream& operator<<(std::ostream& os, Expr e);

} // namespace aether::symbolic
