// Rules for powers (and so for square roots and quotients, which are powers here).
#include "symbolic/ops.h"
#include "symbolic/rule.h"

#include <algorithm>

namespace aether::symbolic {
namespace {

Expr FoldPower(const RuleInput& in) {
    const auto power = Pow(in.Value(kC0), in.Value(kC1));
    return power ? in.ctx.Literal(*power) : Expr();
}

bool IsIntegerLiteral(Expr e) {
    return e->IsLiteral() && e->value().IsInteger();
}

bool IsEvenInteger(Expr e) {
    return IsIntegerLiteral(e) && e->value().num() % 2 == 0;
}

// (x^y)^z = x^(yz) where the left side is real, unless y is even and z makes the result
// lose the sign that y erased: (x^2)^(1/2) = |x|.
bool PowersCombine(const RuleInput& in) {
    Expr y = in[kY];
    return IsIntegerLiteral(in[kZ]) || (y->IsLiteral() && y->value().num() % 2 != 0)
           || in.ranges.IsNonNegative(in[kX]);
}

// (xy)^z = x^z y^z for integer z, or when x > 0 (then y^z is real exactly when (xy)^z is), or
// when both are non-negative.
bool PowerDistributes(const RuleInput& in) {
    return IsIntegerLiteral(in[kZ]) || in.ranges.IsPositive(in[kX])
           || (in.ranges.IsNonNegative(in[kX]) && in.ranges.IsNonNegative(in[kY]));
}

bool NegativeTerm(Expr t) {
    if (t->Is(NodeKind::Mul) && t->arity() > 0) {
        t = t->operand(0);
    }
    return t->IsLiteral() && t->value().IsNegative();
}

// A sum most of whose terms are negated: (-a - b)^2 is (a + b)^2, which then meets the other
// spellings of the same square (a half vector's h_z^2 from h and from -h).
bool MostlyNegated(const RuleInput& in) {
    Expr x = in[kX];
    if (!IsEvenInteger(in[kY]) || !x->Is(NodeKind::Add)) {
        return false;
    }
    const auto negated = std::count_if(x->operands().begin(), x->operands().end(), NegativeTerm);
    return 2 * negated > static_cast<std::ptrdiff_t>(x->arity());
}

} // namespace

const RuleTable& PowRules() {
    static Wilds p;
    using enum FloatSafety;
    static const RuleTable table = {
        // Exact rational powers only (roots of perfect powers); otherwise left alone.
        Rewrite("pow-fold", Pow(p.c0, p.c1), FoldPower, Rounding),
        // pow(x, 1) == x, pow(x, 0) == 1 and pow(1, y) == 1 for every double x, y (C99 F.9.4.4).
        Rewrite("pow-one", Pow(p.x, p.Lit(1)), p.x, Exact),
        Rewrite("pow-zero", Pow(p.x, p.Lit(0)), p.Lit(1), Exact),
        Rewrite("pow-base-one", Pow(p.Lit(1), p.x), p.Lit(1), Exact),
        Rewrite("pow-pow", Pow(Pow(p.x, p.y), p.z), Pow(p.x, p.y * p.z), Domain)
            .When(PowersCombine),
        // An even power erases the sign: (x^2k)^z = |x|^(2kz).
        Rewrite("pow-pow-even", Pow(Pow(p.x, p.y), p.z), Pow(Abs(p.x), p.y * p.z), Rounding)
            .When([](const RuleInput& in) { return IsEvenInteger(in[kY]); }),
        Rewrite("pow-product", Pow(p.x * p.y, p.z), Pow(p.x, p.z) * Pow(p.y, p.z), Rounding)
            .When(PowerDistributes),
        // (-x)^2k = x^2k for every double.
        Rewrite("pow-even-negated", Pow(p.x, p.y), Pow(-p.x, p.y), Exact).When(MostlyNegated),
        // exp(x)^y = exp(xy), both positive.
        Rewrite("pow-exp", Pow(Exp(p.x), p.y), Exp(p.x * p.y), Rounding),
        // A shared condition: the same operations on the side taken.
        Rewrite("pow-select", Pow(Select(p.cond, p.x, p.y), p.z),
                Select(p.cond, Pow(p.x, p.z), Pow(p.y, p.z)), Exact),
    };
    return table;
}

} // namespace aether::symbolic
