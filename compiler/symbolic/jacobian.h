// Jacobians of strategy outputs with respect to their uniforms. A vector output is first
// decomposed over locally constant directions, output = offset + sum_k c_k(u) w_k, so that
// J = W C with W the (constant) directions and C the small matrix of partials of the scalar
// coefficients; an explicit vector decomposes over the axes, a point on a triangle over its
// edges, a direction in a frame over the frame's columns.
#pragma once

#include "symbolic/expr.h"

#include <vector>

namespace aether::symbolic {

using ExprMatrix = std::vector<std::vector<Expr>>; // rows of entries

struct LinearTerm {
    Expr direction;   // locally constant vector
    Expr coefficient; // scalar
};

// v = sum of coefficient * direction, directions distinct; terms whose coefficient is locally
// constant are the offset and are included too (with IsConstant(coefficient)).
std::vector<LinearTerm> Linearize(Expr v);

// Barycentric form: when the coefficients sum to a locally constant s (w0 v0 + w1 v1 + w2 v2
// with w0 + w1 + w2 = 1), the same vector over one direction fewer of the varying ones:
// s v0 + w1 (v1 - v0) + w2 (v2 - v0). Terms come back unchanged otherwise.
std::vector<LinearTerm> RebaseAffine(std::vector<LinearTerm> terms);

// The uniforms u0 .. u(n-1) that e depends on, n = one past the highest index.
std::vector<Expr> UniformsOf(Expr e);

// Simplified partial derivatives: entry (i, j) is d outputs[i] / d variables[j].
ExprMatrix Jacobian(const std::vector<Expr>& outputs, const std::vector<Expr>& variables);

// Symbolic determinant of a square matrix (cofactor expansion; sizes 1 to 4).
Expr Determinant(const ExprMatrix& m);

} // namespace aether::symbolic
