// Patterns for rewrite rules: expressions built from pattern variables (Context::Wild) and
// ordinary nodes, matched structurally against an expression. Sums and products match modulo
// commutativity: the pattern's operands are matched against any subset of the expression's
// operands, and a pattern variable among the operands of a nested sum or product absorbs the
// operands left over (so x*c matches 2*a*b with c = 2, x = a*b). At the top of a rule the left
// over operands are kept aside and put back around the replacement (so x + x matches inside
// a + b + a). Literals and pi match by value, so patterns can live in their own Context.
#pragma once

#include "symbolic/expr.h"

#include <array>
#include <functional>
#include <vector>

namespace aether::symbolic {

constexpr int kMaxWilds = 9;

struct PatternBindings {
    std::array<Expr, kMaxWilds> wild;
    std::vector<Expr> rest; // operands of a top-level sum or product outside the match
};

// Calls `accept` with each way `pattern` matches `e` until it returns true; returns whether one
// was accepted. With `top`, a sum or product pattern may match part of e's operands.
bool Match(Expr pattern, Expr e, PatternBindings& b, bool top,
           const std::function<bool(PatternBindings&)>& accept);

// The pattern with its variables replaced by their bindings, built in `ctx`.
Expr Instantiate(Context& ctx, Expr pattern, const PatternBindings& b);

} // namespace aether::symbolic
