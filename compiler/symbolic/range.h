// Interval bounds of scalar expressions, from the ranges of the leaves: uniforms lie in [0, 1],
// pi is pi, parameters are unbounded. The simplifier uses them for sign conditions (sqrt(x^2) is
// x only if x >= 0). An unknown bound is infinite, and a NaN-producing operation yields the
// whole line. Bounds are computed in double without outward rounding: they only decide signs,
// and rounding is monotone, so a double evaluation of an expression whose bounds are
// non-negative (1 - u0 for u0 <= 1, say) is non-negative too.
#pragma once

#include "symbolic/expr.h"

#include <limits>
#include <unordered_map>

namespace aether::symbolic {

struct Interval {
    double lo = -std::numeric_limits<double>::infinity();
    double hi = std::numeric_limits<double>::infinity();

    bool IsNonNegative() const { return lo >= 0; }
    bool IsPositive() const { return lo > 0; }
    bool IsNonPositive() const { return hi <= 0; }
    bool IsNegative() const { return hi < 0; }
};

class RangeAnalysis {
public:
    Interval Of(Expr e);
    bool IsNonNegative(Expr e) { return Of(e).IsNonNegative(); }
    bool IsPositive(Expr e) { return Of(e).IsPositive(); }
    bool IsNegative(Expr e) { return Of(e).IsNegative(); }

private:
    Interval Compute(Expr e);
    // The bound of e where `condition` holds (or not), for the sides of a select.
    Interval Narrowed(Expr condition, bool holds, Expr e);
    std::unordered_map<const Node*, Interval> memo_;
};

} // namespace aether::symbolic
