// Rational normal form: a scalar expression as one fraction N/D of polynomials whose
// "variables" are atoms (uniforms, parameters, function applications, and sums under
// fractional powers), with rational exponents and coefficients. Bringing sums to a common
// denominator, expanding and cancelling common factors is what turns a density built from
// Jacobian entries into its textbook form (the cosine density into z/pi): the rule tables only
// rewrite locally, this pass sees the whole fraction.
//
// Validity: exponents of one base are added (b^p b^q = b^(p+q)) and powers of products are
// split only under the conditions of the pow-product rule, so the result equals the input
// wherever the input is finite, in real arithmetic (FloatSafety::Domain).
#pragma once

#include "symbolic/expr.h"

namespace aether::symbolic {

// e as a single simplified fraction in lowest terms; e itself if it is not scalar or if the
// expansion grows beyond a fixed size.
Expr Together(Expr e);

// The cheaper (by Cost) of Simplify(e) and Simplify(Together(e)): the simplification used for
// derived densities.
Expr SimplifyFully(Expr e);

} // namespace aether::symbolic
