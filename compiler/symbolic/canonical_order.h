// The canonical operand order of commutative nodes (Add, Mul). It is structural, so it is the
// same in every run: literals, then pi, uniforms by index, parameters by name, components, then
// compound nodes by kind and operands. Sorting operands by it is what makes x*y and y*x the same
// hash-consed node.
#pragma once

#include "symbolic/expr.h"

namespace aether::symbolic {

// <0, 0 or >0 as a sorts before, equal to, or after b.
int CompareCanonical(Expr a, Expr b);

inline bool CanonicalLess(Expr a, Expr b) {
    return CompareCanonical(a, b) < 0;
}

} // namespace aether::symbolic
