// Rules for comparisons and boolean logic. && and || are commutative (their operands are
// canonically ordered and patterns match either order).
#include "symbolic/ops.h"
#include "symbolic/rule.h"

namespace aether::symbolic {
namespace {

template <typename Compare>
auto Fold(Compare compare) {
    return [compare](const RuleInput& in) {
        return in.ctx.Bool(compare(in.Value(kC0), in.Value(kC1)));
    };
}

// Decided by the range analysis: the bounds are closed and contain every value either side
// can take, NaN excepted (a NaN operand makes every comparison false, so such rules are Domain).
bool Below(const RuleInput& in) {
    return in.ranges.Of(in[kX]).hi < in.ranges.Of(in[kY]).lo;
}
bool AtMost(const RuleInput& in) {
    return in.ranges.Of(in[kX]).hi <= in.ranges.Of(in[kY]).lo;
}
bool AtLeast(const RuleInput& in) {
    return in.ranges.Of(in[kX]).lo >= in.ranges.Of(in[kY]).hi;
}
bool Above(const RuleInput& in) {
    return in.ranges.Of(in[kX]).lo > in.ranges.Of(in[kY]).hi;
}

} // namespace

const RuleTable& LogicRules() {
    static Wilds p;
    // A second truth value (the wild x, bool-shaped for the patterns).
    static const Expr other = p.ctx.Wild(kX, WildKind::Any, Shape::Bool());
    using enum FloatSafety;
    static const RuleTable table = {
        // Comparisons of literals are decided exactly in rationals.
        Rewrite("lt-fold", Lt(p.c0, p.c1), Fold([](auto& a, auto& b) { return a < b; }), Exact),
        Rewrite("le-fold", Le(p.c0, p.c1), Fold([](auto& a, auto& b) { return !(b < a); }), Exact),
        Rewrite("eq-fold", Eq(p.c0, p.c1), Fold([](auto& a, auto& b) { return a == b; }), Exact),
        Rewrite("ne-fold", Ne(p.c0, p.c1), Fold([](auto& a, auto& b) { return !(a == b); }), Exact),
        // x < x is false even for NaN; the others differ from IEEE only at NaN.
        Rewrite("lt-self", Lt(p.x, p.x), p.False(), Exact),
        Rewrite("le-self", Le(p.x, p.x), p.True(), Domain),
        Rewrite("eq-self", Eq(p.x, p.x), p.True(), Domain),
        Rewrite("ne-self", Ne(p.x, p.x), p.False(), Domain),
        Rewrite("lt-range-true", Lt(p.x, p.y), p.True(), Domain).When(Below),
        Rewrite("lt-range-false", Lt(p.x, p.y), p.False(), Domain).When(AtLeast),
        Rewrite("le-range-true", Le(p.x, p.y), p.True(), Domain).When(AtMost),
        Rewrite("le-range-false", Le(p.x, p.y), p.False(), Domain).When(Above),
        // Boolean algebra, exact on booleans.
        Rewrite("and-true", And(p.cond, p.True()), p.cond, Exact),
        Rewrite("and-false", And(p.cond, p.False()), p.False(), Exact),
        Rewrite("and-self", And(p.cond, p.cond), p.cond, Exact),
        Rewrite("and-contradiction", And(p.cond, Not(p.cond)), p.False(), Exact),
        // The guards of a density conjoin conditions that its parts share.
        Rewrite("and-absorb", And(p.cond, And(p.cond, other)), And(p.cond, other), Exact),
        Rewrite("or-false", Or(p.cond, p.False()), p.cond, Exact),
        Rewrite("or-true", Or(p.cond, p.True()), p.True(), Exact),
        Rewrite("or-self", Or(p.cond, p.cond), p.cond, Exact),
        Rewrite("or-excluded-middle", Or(p.cond, Not(p.cond)), p.True(), Exact),
        Rewrite("or-absorb", Or(p.cond, Or(p.cond, other)), Or(p.cond, other), Exact),
        Rewrite("not-true", Not(p.True()), p.False(), Exact),
        Rewrite("not-false", Not(p.False()), p.True(), Exact),
        Rewrite("not-not", Not(Not(p.cond)), p.cond, Exact),
        // Negating a comparison flips it, except that NaN makes both the comparison and its
        // flip false.
        Rewrite("not-lt", Not(Lt(p.x, p.y)), Le(p.y, p.x), Domain),
        Rewrite("not-le", Not(Le(p.x, p.y)), Lt(p.y, p.x), Domain),
        Rewrite("not-eq", Not(Eq(p.x, p.y)), Ne(p.x, p.y), Exact),
        Rewrite("not-ne", Not(Ne(p.x, p.y)), Eq(p.x, p.y), Exact),
    };
    return table;
}

} // namespace aether::symbolic
