// The simplifier: a bottom-up pass that rewrites each node with its kind's rule table until no
// rule applies, so that the result is a fixed point of every table. Operands are canonically
// ordered by the builders; rules only see canonical nodes. See docs/symbolic.md for the rule
// format and the cost measure that the density pipeline uses to choose between forms.
#pragma once

#include "symbolic/expr.h"

#include <string>
#include <vector>

namespace aether::symbolic {

struct SimplifyOptions {
    // Record the name of every rule that fired, in order (for tests and `aethc explain`).
    std::vector<std::string>* trace = nullptr;
};

Expr Simplify(Expr e, const SimplifyOptions& options = {});

// Rewrites a simplified expression into forms that round less where its terms cancel:
// 1 - exp(x) as -expm1(x), log(1 + x) as log1p(x), 1 - x^2 as (1 - x)(1 + x), and so on
// (simplify_accuracy.cpp). The result is for evaluation, not for further simplification: the
// simplifier's tables would undo some of these forms, so this runs last.
Expr RewriteForAccuracy(Expr e, const SimplifyOptions& options = {});

} // namespace aether::symbolic
