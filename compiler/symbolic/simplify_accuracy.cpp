// Accuracy rewrites: equal in real arithmetic, and each removes a subtraction that cancels
// catastrophically somewhere in the domain of a sampling strategy (u near 0 or 1, directions
// near the pole). They trade an operation or two for bits, so they are not simplifications;
// RewriteForAccuracy applies them once the simplifier is done.
#include "symbolic/ops.h"
#include "symbolic/range.h"
#include "symbolic/rule.h"
#include "symbolic/simplify.h"

#include <cmath>

namespace aether::symbolic {
namespace {

// A power whose exponent is not a literal (a Phong exponent): literal ones are square roots and
// integer powers, cheaper as they are, and their cancellations have rules of their own.
bool VariablePower(const RuleInput& in) {
    return !in[kX]->IsLiteral() && !in[kY]->IsLiteral();
}

bool NotLiteral(const RuleInput& in) {
    return !in[kX]->IsLiteral();
}

bool NonNegativeUnbounded(const RuleInput& in) {
    const Interval r = in.ranges.Of(in[kX]);
    return r.lo >= 0 && std::isinf(r.hi);
}

// The axis k with y = +-v[k], or -1.
int AxisOfComponent(Expr v, Expr y) {
    if (!v->shape().IsVector()) {
        return -1;
    }
    for (int k = 0; k < v->shape().rows; ++k) {
        Expr c = Simplify(Index(v, k));
        if (c == y || Simplify(-c) == y) {
            return k;
        }
    }
    return -1;
}

bool ComponentOf(const RuleInput& in) {
    return AxisOfComponent(in[kX], in[kY]) >= 0;
}

// dot(v, v) - v[k]^2: the sum of the squares of the other components.
Expr OtherSquares(const RuleInput& in) {
    Expr v = in[kX];
    const int k = AxisOfComponent(v, in[kY]);
    std::vector<Expr> squares;
    for (int i = 0; i < v->shape().rows; ++i) {
        if (i != k) {
            squares.push_back(Pow(Simplify(Index(v, i)), in.ctx.Literal(2)));
        }
    }
    return Add(std::move(squares));
}

// tan^2 of the angle between v and axis k, without cancellation: the other squares over v[k]^2.
Expr TanSquared(const RuleInput& in) {
    return OtherSquares(in) * Pow(in[kY], in.ctx.Literal(-2));
}

// (v[k] / |v|)^z, the cosine of the angle between v and axis k to a power that is not a
// literal (a Phong lobe's n + 1), is (1 + tan^2)^(-z/2) with tan^2 the other squares over
// v[k]^2: the cosine's rounding (an ulp or two) would be multiplied by z, where tan^2 carries
// no cancellation. Equal for v[k] > 0; where v[k] < 0 the left side is not real, which the
// guards exclude.
bool VariablePowerOfCosine(const RuleInput& in) {
    return !in[kZ]->IsLiteral() && ComponentOf(in);
}

Expr PowerOfCosine(const RuleInput& in) {
    return Exp(in.ctx.Literal(-1, 2) * in[kZ] * Log1p(TanSquared(in)));
}

} // namespace

const RuleTable& AddAccuracyRules() {
    static Wilds p;
    static const Expr v = p.ctx.Wild(kX, WildKind::Any, Shape::Vector(3));
    using enum FloatSafety;
    static const RuleTable table = {
        // dot(v, v) / v[k]^2 - 1 = tan^2 of the angle between v and axis k (the half vector
        // v = x + o of a reflection about a normal near the pole) is the sum of the other two
        // squares over v[k]^2, which does not cancel where v[k] dominates.
        Rewrite("dot-over-square-minus-one", p.Lit(-1) + Dot(v, v) * Pow(p.y, p.Lit(-2)),
                TanSquared, Rounding)
            .When(ComponentOf),
        Rewrite(
            "one-minus-dot-over-square", p.Lit(1) + p.Lit(-1) * Dot(v, v) * Pow(p.y, p.Lit(-2)),
            [](const RuleInput& in) { return in.ctx.Literal(-1) * TanSquared(in); }, Rounding)
            .When(ComponentOf),
        // exp(x) - 1 loses every bit as x -> 0 (exp(x) rounds to 1); expm1 is accurate there
        // and agrees elsewhere within an ulp (C99 7.12.6.3).
        Rewrite("exp-minus-one", Exp(p.x) + p.Lit(-1), Expm1(p.x), Rounding),
        Rewrite("one-minus-exp", p.Lit(1) + p.Lit(-1) * Exp(p.x), p.Lit(-1) * Expm1(p.x), Rounding),
        // 1 - x^y = -expm1(y log x) for a variable y: x^y rounds near 1 where x
        // is near 1 or y near 0 (the cosine u^(1/(n+1)) of a Phong lobe of high n), and its
        // difference from 1 keeps only the bits beyond; y log x keeps them all. At x = 0 both
        // sides are 1 (y > 0) or -inf (y < 0).
        Rewrite("one-minus-power", p.Lit(1) + p.Lit(-1) * Pow(p.x, p.y),
                p.Lit(-1) * Expm1(p.y * Log(p.x)), Rounding)
            .When(VariablePower),
        Rewrite("power-minus-one", Pow(p.x, p.y) + p.Lit(-1), Expm1(p.y * Log(p.x)), Rounding)
            .When(VariablePower),
        // 1 - 1/(1 + x) = x/(1 + x): the left side cancels as x -> 0 (GGX's u = 1 - cos^2
        // form); the right side has one rounding per operation and no cancellation. For an x
        // in [0, inf] (tan^2 of a sampled direction, infinite at the horizon for u0 = 1) it is
        // written 1/(1 + 1/x), which is also accurate and stays finite there (x/(1 + x) is
        // inf/inf); elsewhere x/(1 + x) avoids dividing by x = 0.
        Rewrite("one-minus-reciprocal-unbounded",
                p.Lit(1) + p.Lit(-1) * Pow(p.Lit(1) + p.x, p.Lit(-1)),
                Pow(p.Lit(1) + Pow(p.x, p.Lit(-1)), p.Lit(-1)), Rounding)
            .When(NonNegativeUnbounded),
        Rewrite("one-minus-reciprocal", p.Lit(1) + p.Lit(-1) * Pow(p.Lit(1) + p.x, p.Lit(-1)),
                p.x * Pow(p.Lit(1) + p.x, p.Lit(-1)), Rounding),
        // 1 - x^2 = (1 - x)(1 + x): for x in [1/2, 2], 1 - x is exact (Sterbenz), so the
        // product has two roundings where x^2 - 1 cancels (sin from cos near the pole).
        Rewrite("difference-of-squares", p.Lit(1) + p.Lit(-1) * Pow(p.x, p.Lit(2)),
                (p.Lit(1) - p.x) * (p.Lit(1) + p.x), Rounding)
            .When(NotLiteral),
        // x^-2 - 1 = (1 - x)(1 + x) x^-2 and its negation likewise (tan^2 from cos near the
        // pole, Beckmann and GGX).
        Rewrite("one-minus-inverse-square", p.Lit(1) + p.Lit(-1) * Pow(p.x, p.Lit(-2)),
                p.Lit(-1) * (p.Lit(1) - p.x) * (p.Lit(1) + p.x) * Pow(p.x, p.Lit(-2)), Rounding)
            .When(NotLiteral),
        Rewrite("inverse-square-minus-one", Pow(p.x, p.Lit(-2)) + p.Lit(-1),
                (p.Lit(1) - p.x) * (p.Lit(1) + p.x) * Pow(p.x, p.Lit(-2)), Rounding)
            .When(NotLiteral),
    };
    return table;
}

const RuleTable& PowAccuracyRules() {
    static Wilds p;
    static const Expr v = p.ctx.Wild(kX, WildKind::Any, Shape::Vector(3));
    static const RuleTable table = {
        Rewrite("power-of-cosine", Pow(p.y * Pow(Dot(v, v), p.Lit(-1, 2)), p.z), PowerOfCosine,
                FloatSafety::Domain)
            .When(VariablePowerOfCosine),
    };
    return table;
}

const RuleTable& LogAccuracyRules() {
    static Wilds p;
    using enum FloatSafety;
    static const RuleTable table = {
        // log(1 + x) loses the bits of x that 1 + x rounds away; log1p keeps them.
        Rewrite("log-one-plus", Log(p.Lit(1) + p.x), Log1p(p.x), Rounding).When(NotLiteral),
    };
    return table;
}

} // namespace aether::symbolic
