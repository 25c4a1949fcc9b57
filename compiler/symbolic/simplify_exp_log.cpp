// Rules for exp and log.
#include "symbolic/ops.h"
#include "symbolic/rule.h"

namespace aether::symbolic {

const RuleTable& ExpLogRules() {
    static Wilds p;
    using enum FloatSafety;
    static const RuleTable table = {
        // exp(0) == 1 and log(1) == 0 exactly (C99 F.9.3).
        Rewrite("exp-zero", Exp(p.Lit(0)), p.Lit(1), Exact),
        Rewrite("log-one", Log(p.Lit(1)), p.Lit(0), Exact),
        // Inverse pairs: exp(log x) needs x > 0 on the left; log(exp x) needs exp x finite.
        Rewrite("exp-log", Exp(Log(p.x)), p.x, Rounding),
        Rewrite("log-exp", Log(Exp(p.x)), p.x, Rounding),
        // log(x^y) = y log x for x > 0 (for x < 0 an even y would make the right side NaN).
        Rewrite("log-pow", Log(Pow(p.x, p.y)), p.y * Log(p.x), Rounding)
            .When([](const RuleInput& in) { return in.ranges.IsPositive(in[kX]); }),
        // exp(c log x) = x^c, and the right side is also real for x < 0 and integer c.
        Rewrite("exp-scaled-log", Exp(p.c0 * Log(p.x)), Pow(p.x, p.c0), Domain),
        // Piecewise hoisting (see HoistSelect).
        Rewrite("hoist-select-exp-log", p.x, HoistSelect, Exact),
    };
    return table;
}

} // namespace aether::symbolic
