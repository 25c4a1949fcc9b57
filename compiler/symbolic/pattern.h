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
#include <concepts>
#include <memory>
#include <type_traits>
#include <vector>

namespace aether::symbolic {

constexpr int kMaxWilds = 9;

class CommutativeMatcher;

struct PatternBindings {
    std::array<Expr, kMaxWilds> wild;
    // The operands of a top-level sum or product outside the match, in canonical order, while
    // the acceptor runs. Built only when asked for: a rule's predicate rejects most matches
    // without them, and building them for each match of a long sum is quadratic.
    std::vector<Expr> Rest() const;

    const CommutativeMatcher* top = nullptr; // the top-level matcher that has them, if any
};

// What Match calls with each way a pattern matches: a non-owning reference to a callable, valid
// while the callable lives. Matching nests one callback per pattern operand, and std::function
// would allocate for most of those closures.
class MatchAccept {
public:
    template <typename F>
        requires(!std::same_as<std::remove_cvref_t<F>, MatchAccept>
                 && std::is_invocable_r_v<bool, F&, PatternBindings&>)
    MatchAccept(F&& f)
        : callable_(const_cast<void*>(static_cast<const void*>(std::addressof(f)))),
          call_([](void* c, PatternBindings& b) -> bool {
              return (*static_cast<std::remove_reference_t<F>*>(c))(b);
          }) {}

    bool operator()(PatternBindings& b) const { return call_(callable_, b); }

private:
    void* callable_;
    bool (*call_)(void*, PatternBindings&);
};

// Calls `accept` with each way `pattern` matches `e` until it returns true; returns whether one
// was accepted. With `top`, a sum or product pattern may match part of e's operands.
bool Match(Expr pattern, Expr e, PatternBindings& b, bool top, MatchAccept accept);

// The pattern with its variables replaced by their bindings, built in `ctx`.
Expr Instantiate(Context& ctx, Expr pattern, const PatternBindings& b);

} // namespace aether::symbolic
