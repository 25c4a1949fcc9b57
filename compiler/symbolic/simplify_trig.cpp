// Rules for the trigonometric functions and their inverses.
#include "symbolic/ops.h"
#include "symbolic/rule.h"

#include <numbers>

namespace aether::symbolic {
namespace {

bool NegativeLiteral(const RuleInput& in) {
    return in.Value(kC0).IsNegative();
}

// Whether the bounds of x lie inside [lo, hi] (these rules undo a periodic function, which is
// only an identity on one period).
auto Within(double lo, double hi) {
    return [lo, hi](const RuleInput& in) {
        const Interval r = in.ranges.Of(in[kX]);
        return r.lo >= lo && r.hi <= hi;
    };
}

constexpr double kPi = std::numbers::pi;

// c0 is an even integer: c0 * pi is a whole number of turns.
bool WholeTurns(const RuleInput& in) {
    const Rational& c = in.Value(kC0);
    return c.IsInteger() && c.num() % 2 == 0;
}

} // namespace

const RuleTable& TrigRules() {
    static Wilds p;
    using enum FloatSafety;
    static const Expr x2 = Pow(p.x, p.Lit(2));
    static const RuleTable table = {
        // Values at 0 are exact in C99 (F.9.1, F.9.2).
        Rewrite("sin-zero", Sin(p.Lit(0)), p.Lit(0), Exact),
        Rewrite("cos-zero", Cos(p.Lit(0)), p.Lit(1), Exact),
        Rewrite("tan-zero", Tan(p.Lit(0)), p.Lit(0), Exact),
        Rewrite("asin-zero", Asin(p.Lit(0)), p.Lit(0), Exact),
        Rewrite("acos-one", Acos(p.Lit(1)), p.Lit(0), Exact),
        Rewrite("atan-zero", Atan(p.Lit(0)), p.Lit(0), Exact),
        // Odd and even symmetry: libm's sin, tan, asin and atan are odd and cos is even to the
        // bit, so moving a negative literal out is exact when it is -1 and rounds once otherwise.
        Rewrite("sin-odd", Sin(p.c0 * p.x), -Sin(-p.c0 * p.x), Rounding).When(NegativeLiteral),
        Rewrite("cos-even", Cos(p.c0 * p.x), Cos(-p.c0 * p.x), Rounding).When(NegativeLiteral),
        Rewrite("tan-odd", Tan(p.c0 * p.x), -Tan(-p.c0 * p.x), Rounding).When(NegativeLiteral),
        Rewrite("asin-odd", Asin(p.c0 * p.x), -Asin(-p.c0 * p.x), Rounding).When(NegativeLiteral),
        Rewrite("atan-odd", Atan(p.c0 * p.x), -Atan(-p.c0 * p.x), Rounding).When(NegativeLiteral),
        // A function of its inverse is the identity wherever the inverse is defined.
        // Whole turns: sin and cos have period 2 pi (x + 2 pi rounds, so only Rounding).
        Rewrite("sin-period", Sin(p.x + p.c0 * p.ctx.Pi()), Sin(p.x), Rounding).When(WholeTurns),
        Rewrite("cos-period", Cos(p.x + p.c0 * p.ctx.Pi()), Cos(p.x), Rounding).When(WholeTurns),
        Rewrite("sin-asin", Sin(Asin(p.x)), p.x, Rounding),
        Rewrite("cos-acos", Cos(Acos(p.x)), p.x, Rounding),
        Rewrite("tan-atan", Tan(Atan(p.x)), p.x, Rounding),
        // Trig of inverse trig, algebraically (the square roots are real on the same domain).
        Rewrite("cos-asin", Cos(Asin(p.x)), Sqrt(1 - x2), Rounding),
        Rewrite("sin-acos", Sin(Acos(p.x)), Sqrt(1 - x2), Rounding),
        Rewrite("sin-atan", Sin(Atan(p.x)), p.x * Pow(1 + x2, p.Lit(-1, 2)), Rounding),
        Rewrite("cos-atan", Cos(Atan(p.x)), Pow(1 + x2, p.Lit(-1, 2)), Rounding),
        Rewrite("tan-asin", Tan(Asin(p.x)), p.x * Pow(1 - x2, p.Lit(-1, 2)), Rounding),
        Rewrite("tan-acos", Tan(Acos(p.x)), Sqrt(1 - x2) / p.x, Rounding),
        // An inverse of its function is the identity only on the principal branch.
        Rewrite("asin-sin", Asin(Sin(p.x)), p.x, Rounding).When(Within(-kPi / 2, kPi / 2)),
        Rewrite("acos-cos", Acos(Cos(p.x)), p.x, Rounding).When(Within(0, kPi)),
        Rewrite("atan-tan", Atan(Tan(p.x)), p.x, Rounding).When(Within(-kPi / 2, kPi / 2)),
        // Polar normalisation: the angle of (r cos x, r sin x) for r > 0, x in (-pi, pi].
        Rewrite("atan2-polar", Atan2(p.y * Sin(p.x), p.y * Cos(p.x)), p.x, Rounding)
            .When([](const RuleInput& in) {
                return in.ranges.IsPositive(in[kY]) && Within(-kPi, kPi)(in);
            }),
        Rewrite("atan2-unit", Atan2(Sin(p.x), Cos(p.x)), p.x, Rounding).When(Within(-kPi, kPi)),
        // Piecewise hoisting (see HoistSelect).
        Rewrite("hoist-select-trig", p.x, HoistSelect, Exact),
    };
    return table;
}

} // namespace aether::symbolic
