// The cost measure: the operations an expression costs to evaluate once, each distinct node
// counted once (the DAG is evaluated with common subexpressions shared), weighted roughly by
// latency on a current CPU. Used to choose between equivalent forms, and reported by tests.
#pragma once

#include "symbolic/expr.h"

namespace aether::symbolic {

// The weight of one node itself (not its operands).
int NodeCost(Expr e);
// The weighted count over the distinct nodes of e.
int Cost(Expr e);
// The number of distinct operation nodes (weight 1 each, leaves and literals free).
int OperationCount(Expr e);

} // namespace aether::symbolic
