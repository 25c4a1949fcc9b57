// Rules for products. As for sums, a pattern matches any subset of a product's factors.
#include "symbolic/ops.h"
#include "symbolic/rule.h"

namespace aether::symbolic {
namespace {

Expr FoldProduct(const RuleInput& in) {
    const auto product = Mul(in.Value(kC0), in.Value(kC1));
    return product ? in.ctx.Literal(*product) : Expr();
}

Expr ScaleComponents(const RuleInput& in) {
    std::vector<Expr> parts;
    for (Expr c : in[kY]->operands()) {
        parts.push_back(in[kX] * c);
    }
    return MakeVector(std::move(parts));
}

} // namespace

const RuleTable& MulRules() {
    static Wilds p;
    using enum FloatSafety;
    static const RuleTable table = {
        // Exact in rationals; one rounding instead of three.
        Rewrite("mul-fold", p.c0 * p.c1, FoldProduct, Rounding),
        // x * 1 == x for every double.
        Rewrite("mul-one", p.x * p.Lit(1), p.x, Exact),
        // x * 0 is 0 for finite x (NaN for infinite x, where the left side is not finite).
        Rewrite(
            "mul-zero", p.x * p.y,
            [](const RuleInput& in) { return Zero(in.ctx, (in[kX] * in[kY])->shape()); }, Domain)
            .When([](const RuleInput& in) { return IsZero(in[kY]); }),
        // pow(x, 2) is correctly rounded x * x.
        Rewrite("mul-self", p.x * p.x, Pow(p.x, p.Lit(2)), Rounding),
        // x * x^y = x^(y+1) wherever both sides are real; x * x^-1 -> 1 also at x = 0.
        Rewrite("mul-power-base", p.x * Pow(p.x, p.y), Pow(p.x, p.y + 1), Domain),
        Rewrite("mul-powers", Pow(p.x, p.y) * Pow(p.x, p.z), Pow(p.x, p.y + p.z), Domain),
        // A literal factor distributed over a sum meets like terms; one rounding per term.
        Rewrite("mul-distribute-literal", p.c0 * (p.x + p.y), p.c0 * p.x + p.c0 * p.y, Rounding),
        // exp(x) exp(y) = exp(x + y); the right side overflows no earlier.
        Rewrite("mul-exp", Exp(p.x) * Exp(p.y), Exp(p.x + p.y), Rounding),
        // sin/cos -> tan: both sides are infinite or undefined exactly where cos(x) = 0.
        Rewrite("mul-tan", Sin(p.x) * Pow(Cos(p.x), p.Lit(-1)), Tan(p.x), Rounding),
        // A shared condition: the same operations on the side taken.
        Rewrite("mul-select", Select(p.cond, p.x, p.y) * Select(p.cond, p.z, p.w),
                Select(p.cond, p.x * p.z, p.y * p.w), Exact),
        // A literal moves into both sides, so that a difference of selects on one condition
        // meets add-select: the same product on the side taken.
        Rewrite("mul-literal-select", p.c0 * Select(p.cond, p.x, p.y),
                Select(p.cond, p.c0 * p.x, p.c0 * p.y), Exact),
        // A factor moves into a select with a side 0 (a derivative of a piecewise map), so
        // that terms on one condition meet add-select; x * 0 on the other side is 0 for finite x.
        Rewrite(
            "mul-into-zero-select", p.x * Select(p.cond, p.y, p.z),
            [](const RuleInput& in) { return Select(in[kCond], in[kX] * in[kY], in[kX] * in[kZ]); },
            Domain)
            .When([](const RuleInput& in) {
                return in[kX]->shape().IsScalar() && (IsZero(in[kY]) || IsZero(in[kZ]))
                       && !in[kX]->Is(NodeKind::Select);
            }),
        // Polar normalisation: hypot(x, y) cos(atan2(y, x)) = x, also at x = y = 0 (0 * 1).
        Rewrite("mul-polar-x",
                Pow(Pow(p.x, p.Lit(2)) + Pow(p.y, p.Lit(2)), p.Lit(1, 2)) * Cos(Atan2(p.y, p.x)),
                p.x, Rounding),
        Rewrite("mul-polar-y",
                Pow(Pow(p.x, p.Lit(2)) + Pow(p.y, p.Lit(2)), p.Lit(1, 2)) * Sin(Atan2(p.y, p.x)),
                p.y, Rounding),
        // A scalar times an explicit vector is the vector of products (what evaluation does).
        Rewrite("mul-scale-vector", p.x * p.y, ScaleComponents, Exact)
            .When([](const RuleInput& in) {
                return in[kX]->shape().IsScalar() && in[kY]->Is(NodeKind::MakeVector);
            }),
    };
    return table;
}

} // namespace aether::symbolic
