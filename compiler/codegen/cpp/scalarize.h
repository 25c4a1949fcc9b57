// Vector and matrix expressions as scalar ones, for backends that compute one lane at a time:
// component i of vec3(a, b, c) + w is a + w[i], dot products become sums of products, and so
// on down to the components of vector and matrix parameters, which stay as Index nodes
// (`v[i]`, `M[c][r]`). Structural: no simplification beyond what the builders do, so equal
// components of shared subexpressions are the same node (and computed once).
#pragma once

#include "symbolic/expr.h"

#include <map>
#include <unordered_map>
#include <utility>

namespace aether::codegen::cpp {

class Scalarizer {
public:
    // A scalar or boolean expression with no vector-valued node left inside.
    symbolic::Expr Scalar(symbolic::Expr e);
    // Component i of a vector-valued expression, as a scalar expression.
    symbolic::Expr Component(symbolic::Expr v, int i);

private:
    symbolic::Expr ScalarUncached(symbolic::Expr e);
    symbolic::Expr ComponentUncached(symbolic::Expr v, int i);
    symbolic::Expr Entry(symbolic::Expr m, int row, int column);

    // Shared subexpressions are scalarized once (a DAG walked as a tree can be exponential).
    std::unordered_map<const symbolic::Node*, symbolic::Expr> scalars_;
    std::map<std::pair<const symbolic::Node*, int>, symbolic::Expr> components_;
};

} // namespace aether::codegen::cpp
