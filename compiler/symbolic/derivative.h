// Symbolic differentiation with respect to one scalar leaf (a uniform or a scalar parameter),
// for every node kind: vectors and matrices componentwise, variable exponents, the inverse
// trigonometric functions, abs/sign/min/max and select (casewise; the derivative is that of
// the side taken, as for any piecewise function away from its switching points). Comparisons and
// logic are piecewise constant and never differentiated. The result is unsimplified except
// that zero terms are not built.
#pragma once

#include "symbolic/expr.h"

namespace aether::symbolic {

Expr Differentiate(Expr e, Expr variable);

} // namespace aether::symbolic
