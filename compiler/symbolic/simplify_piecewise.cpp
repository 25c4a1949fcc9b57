// Rules for select (piecewise expressions) and the piecewise functions abs, sign, min, max.
#include "symbolic/ops.h"
#include "symbolic/rule.h"

#include <cmath>

namespace aether::symbolic {
namespace {

bool NonNegative(const RuleInput& in) {
    return in.ranges.IsNonNegative(in[kX]);
}
bool NonPositive(const RuleInput& in) {
    return in.ranges.Of(in[kX]).IsNonPositive();
}
bool BooleanX(const RuleInput& in) {
    return in[kX]->shape().IsBool();
}
bool FirstBelow(const RuleInput& in) {
    return in.ranges.Of(in[kX]).hi <= in.ranges.Of(in[kY]).lo;
}
bool SecondBelow(const RuleInput& in) {
    return in.ranges.Of(in[kY]).hi <= in.ranges.Of(in[kX]).lo;
}

Expr FoldAbs(const RuleInput& in) {
    const Rational& c = in.Value(kC0);
    return in.ctx.Literal(c.IsNegative() ? Negate(c) : c);
}

} // namespace

const RuleTable& PiecewiseRules() {
    static Wilds p;
    // x as a truth value (for the patterns' shapes; BooleanX checks what it matched).
    static const Expr truth = p.ctx.Wild(kX, WildKind::Any, Shape::Bool());
    using enum FloatSafety;
    static const RuleTable table = {
        // abs and sign of what the range analysis proves the sign of: the same double.
        Rewrite("abs-fold", Abs(p.c0), FoldAbs, Exact),
        Rewrite("abs-nonnegative", Abs(p.x), p.x, Exact).When(NonNegative),
        Rewrite("abs-nonpositive", Abs(p.x), -p.x, Exact).When(NonPositive),
        // |-x| = |x|; a literal other than -1 is pulled out with one rounding.
        Rewrite("abs-negated", Abs(p.c0 * p.x), Abs(-p.c0 * p.x), Rounding)
            .When([](const RuleInput& in) { return in.Value(kC0).IsNegative(); }),
        Rewrite("sign-positive", Sign(p.x), p.Lit(1), Exact).When([](const RuleInput& in) {
            return in.ranges.IsPositive(in[kX]);
        }),
        Rewrite("sign-negative", Sign(p.x), p.Lit(-1), Exact).When([](const RuleInput& in) {
            return in.ranges.IsNegative(in[kX]);
        }),
        Rewrite("sign-zero", Sign(p.Lit(0)), p.Lit(0), Exact),
        // min/max of ordered operands (the bounds are closed, so ties pick an equal value).
        Rewrite("min-self", Min(p.x, p.x), p.x, Exact),
        Rewrite("max-self", Max(p.x, p.x), p.x, Exact),
        Rewrite("min-ordered-first", Min(p.x, p.y), p.x, Exact).When(FirstBelow),
        Rewrite("min-ordered-second", Min(p.x, p.y), p.y, Exact).When(SecondBelow),
        Rewrite("max-ordered-first", Max(p.x, p.y), p.y, Exact).When(FirstBelow),
        Rewrite("max-ordered-second", Max(p.x, p.y), p.x, Exact).When(SecondBelow),
        // Piecewise pruning: a constant condition picks its side; equal sides need no
        // condition; an inner select on the same condition is decided by the outer one.
        Rewrite("select-true", Select(p.True(), p.x, p.y), p.x, Exact),
        Rewrite("select-false", Select(p.False(), p.x, p.y), p.y, Exact),
        Rewrite("select-same", Select(p.cond, p.x, p.x), p.x, Exact),
        Rewrite("select-not", Select(Not(p.cond), p.x, p.y), Select(p.cond, p.y, p.x), Exact),
        Rewrite("select-prune-then", Select(p.cond, Select(p.cond, p.x, p.y), p.z),
                Select(p.cond, p.x, p.z), Exact),
        Rewrite("select-prune-else", Select(p.cond, p.x, Select(p.cond, p.y, p.z)),
                Select(p.cond, p.x, p.z), Exact),
        // A select between truth values is a connective (a guard over pieces, some of which
        // need no condition).
        Rewrite(
            "select-true-side", Select(p.cond, p.True(), truth),
            [](const RuleInput& in) { return Or(in[kCond], in[kX]); }, Exact)
            .When(BooleanX),
        Rewrite(
            "select-false-side", Select(p.cond, truth, p.False()),
            [](const RuleInput& in) { return And(in[kCond], in[kX]); }, Exact)
            .When(BooleanX),
        // Piecewise hoisting (see HoistSelect).
        Rewrite("hoist-select-abs-sign", p.x, HoistSelect, Exact),
    };
    return table;
}

} // namespace aether::symbolic
