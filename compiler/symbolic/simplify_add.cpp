// Rules for sums. A sum rule's pattern matches any subset of a sum's terms (pattern.h), so
// `x + x` also rewrites a + b + a.
#include "symbolic/ops.h"
#include "symbolic/rule.h"

namespace aether::symbolic {
namespace {

Expr FoldSum(const RuleInput& in) {
    const auto sum = Add(in.Value(kC0), in.Value(kC1));
    return sum ? in.ctx.Literal(*sum) : Expr();
}

Expr AddComponents(const RuleInput& in) {
    std::vector<Expr> parts;
    for (std::size_t i = 0; i < in[kX]->arity(); ++i) {
        parts.push_back(in[kX]->operand(i) + in[kY]->operand(i));
    }
    return MakeVector(std::move(parts));
}

bool BothVectors(const RuleInput& in) {
    return in[kX]->Is(NodeKind::MakeVector) && in[kY]->Is(NodeKind::MakeVector);
}

} // namespace

const RuleTable& AddRules() {
    static Wilds p;
    using enum FloatSafety;
    static const RuleTable table = {
        // Folding is exact in rationals; the folded literal rounds once where the sum of the two
        // doubles would round three times.
        Rewrite("add-fold", p.c0 + p.c1, FoldSum, Rounding),
        // x + 0 == x for every double but -0 (which becomes +0, a difference no density sees).
        Rewrite(
            "add-zero", p.x + p.y, [](const RuleInput& in) { return in[kX]; }, Exact)
            .When([](const RuleInput& in) { return IsZero(in[kY]); }),
        // x + x and 2x are the same double (scaling by 2 is exact).
        // The round trip of a polar pair: (x, y) = h (cos a, sin a) with h = hypot(x, y) and
        // a = atan2(y, x), so (r cos a - x)^2 + (r sin a - y)^2 = (r - h)^2 (cos^2 + sin^2).
        // Also where x = y = 0 (a = 0, both sides r^2).
        Rewrite("add-polar-residual",
                Pow(p.z * Cos(Atan2(p.y, p.x)) - p.x, p.Lit(2))
                    + Pow(p.z * Sin(Atan2(p.y, p.x)) - p.y, p.Lit(2)),
                Pow(p.z - Pow(Pow(p.x, p.Lit(2)) + Pow(p.y, p.Lit(2)), p.Lit(1, 2)), p.Lit(2)),
                Rounding),
        Rewrite("add-self", p.x + p.x, p.Lit(2) * p.x, Exact),
        // Collecting like terms: (c + 1)x rounds once where x + cx rounds twice.
        Rewrite("add-like-term", p.x + p.c0 * p.x, (p.c0 + 1) * p.x, Rounding),
        Rewrite("add-like-terms", p.c0 * p.x + p.c1 * p.x, (p.c0 + p.c1) * p.x, Rounding),
        // sin^2 + cos^2 = 1 holds in the reals; in doubles the left side is within 2 ulp of 1.
        Rewrite("add-pythagoras", Pow(Sin(p.x), p.Lit(2)) + Pow(Cos(p.x), p.Lit(2)), p.Lit(1),
                Rounding),
        Rewrite("add-pythagoras-scaled",
                p.y * Pow(Sin(p.x), p.Lit(2)) + p.y * Pow(Cos(p.x), p.Lit(2)), p.y, Rounding),
        // 1 - sin^2 cancels catastrophically near |sin| = 1; cos^2 does not. Also cheaper.
        Rewrite("add-one-minus-sin2", 1 - Pow(Sin(p.x), p.Lit(2)), Pow(Cos(p.x), p.Lit(2)),
                Rounding),
        Rewrite("add-one-minus-cos2", 1 - Pow(Cos(p.x), p.Lit(2)), Pow(Sin(p.x), p.Lit(2)),
                Rounding),
        // Hoisting a shared condition evaluates the same operations on the side taken.
        Rewrite("add-select", Select(p.cond, p.x, p.y) + Select(p.cond, p.z, p.w),
                Select(p.cond, p.x + p.z, p.y + p.w), Exact),
        // Componentwise addition is what a vector sum evaluates to.
        Rewrite("add-vectors", p.x + p.y, AddComponents, Exact).When(BothVectors),
    };
    return table;
}

} // namespace aether::symbolic
