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

// y + x y -> (1 + x) y for a y that is one factor (not a literal, sum or product: those are
// collected or distributed by the other rules) and a cofactor x = c u_j, a uniform with an
// optional literal: A - u A is where a preimage is substituted for u. Wider cofactors would
// factor the sums that identity proofs cancel term by term (the refraction's unit length).
// The cofactor is x because the first wildcard of a nested product absorbs its leftover
// factors (pattern.cpp): x stands for all of -1 * u0 in y - u0 y.
bool FactorsOut(const RuleInput& in) {
    Expr y = in[kY];
    if (!y->shape().IsScalar() || y->IsLiteral() || y->Is(NodeKind::Add) || y->Is(NodeKind::Mul)) {
        return false;
    }
    Expr x = in[kX];
    if (x->Is(NodeKind::Mul) && x->arity() == 2 && x->operand(0)->IsLiteral()) {
        x = x->operand(1);
    }
    return x->Is(NodeKind::Uniform);
}

// t == -c w^k for a literal c and k > 0 (w^1 being w), in the simplifier's forms: -w^k is
// -1 * w^k, c w^k a product whose literal is its first factor.
bool Cancels(Expr t, const Rational& c, Expr w, const Rational& k) {
    const auto isPower = [&](Expr e) {
        return k == Rational(1)
                   ? e == w
                   : e->Is(NodeKind::Pow) && e->operand(0) == w && e->operand(1)->IsLiteral(k);
    };
    if (c == Rational(-1) && isPower(t)) {
        return true;
    }
    return t->Is(NodeKind::Mul) && t->arity() == 2 && t->operand(0)->IsLiteral(Negate(c))
           && isPower(t->operand(1));
}

// c + (... - c w^k) / w^k -> (...) / w^k: the term that cancels c leaves before anything
// rounds. tan^2 = 1 / cos^2 - 1 written 1 - |h|^2 / h_z^2 (a half vector's) loses every digit
// near the pole in float, where -(h_x^2 + h_y^2) / h_z^2 keeps them.
Expr CancelOverDenominator(const RuleInput& in) {
    Expr sum = in[kY];
    const Rational& k = in.Value(kC1);
    if (!sum->Is(NodeKind::Add) || !k.IsInteger() || !k.IsNegative()) {
        return Expr();
    }
    std::vector<Expr> rest;
    bool removed = false;
    for (Expr t : sum->operands()) {
        if (!removed && Cancels(t, in.Value(kC0), in[kW], Negate(k))) {
            removed = true;
        } else {
            rest.push_back(t);
        }
    }
    if (!removed) {
        return Expr();
    }
    return Add(std::move(rest)) * Pow(in[kW], in[kC1]);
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
        // Factoring A - u A into (1 - u) A keeps 1 - u whole, so a preimage substituted for u
        // meets the 1 in one sum (1 - (1 - e^Y) = e^Y) instead of A and A e^Y - A cancelling
        // where e^Y is small (the Beckmann tails).
        Rewrite("add-factor", p.y + p.x * p.y, (1 + p.x) * p.y, Rounding).When(FactorsOut),
        // 1 + expm1(x) is exp(x) in the reals; exp(x) rounds once where the sum loses the low
        // bits of expm1(x) for x << 0.
        Rewrite("add-one-plus-expm1", 1 + Expm1(p.x), Exp(p.x), Rounding),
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
        // Exact where w != 0 (there the left side is not finite).
        Rewrite("add-cancel-over-denominator", p.c0 + p.y * Pow(p.w, p.c1), CancelOverDenominator,
                Domain),
        // Componentwise addition is what a vector sum evaluates to.
        Rewrite("add-vectors", p.x + p.y, AddComponents, Exact).When(BothVectors),
    };
    return table;
}

} // namespace aether::symbolic
