#include "symbolic/range.h"

#include "symbolic/context.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace aether::symbolic {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
const Interval kAll{};

Interval Point(double x) {
    return {x, x};
}

Interval Plus(Interval a, Interval b) {
    return {a.lo + b.lo, a.hi + b.hi};
}

double SafeMul(double a, double b) {
    return (a == 0 || b == 0) ? 0 : a * b;
}

Interval Times(Interval a, Interval b) {
    const double p[4] = {SafeMul(a.lo, b.lo), SafeMul(a.lo, b.hi), SafeMul(a.hi, b.lo),
                         SafeMul(a.hi, b.hi)};
    return {*std::min_element(p, p + 4), *std::max_element(p, p + 4)};
}

Interval Monotone(Interval a, double (*f)(double)) {
    return {f(a.lo), f(a.hi)};
}

Interval Power(Interval base, const Rational& p) {
    const double e = p.ToDouble();
    if (p.IsInteger()) {
        const bool even = p.num() % 2 == 0;
        if (p.num() > 0) {
            if (!even || base.lo >= 0) {
                return {std::pow(base.lo, e), std::pow(base.hi, e)};
            }
            if (base.hi <= 0) {
                return {std::pow(base.hi, e), std::pow(base.lo, e)};
            }
            return {0, std::max(std::pow(base.lo, e), std::pow(base.hi, e))};
        }
        // A non-negative base: 0^-k is +inf, the bound of 1 / (1 - u0).
        if (base.lo >= 0) {
            return {std::pow(base.hi, e), std::pow(base.lo, e)};
        }
        if (base.hi < 0 && even) {
            return {std::pow(base.lo, e), std::pow(base.hi, e)};
        }
        if (base.hi < 0) {
            return {std::pow(base.hi, e), std::pow(base.lo, e)};
        }
        return even ? Interval{0, kInf} : kAll;
    }
    // A fractional power is real only for a non-negative base.
    const double lo = std::max(base.lo, 0.0);
    if (base.hi < 0) {
        return kAll;
    }
    return e > 0 ? Interval{std::pow(lo, e), std::pow(base.hi, e)}
                 : Interval{std::pow(base.hi, e), std::pow(lo, e)};
}

} // namespace

Interval RangeAnalysis::Of(Expr e) {
    if (auto it = memo_.find(e.get()); it != memo_.end()) {
        return it->second;
    }
    Interval r = e->shape().IsScalar() ? Compute(e) : kAll;
    if (std::isnan(r.lo) || std::isnan(r.hi)) {
        r = kAll;
    }
    memo_.emplace(e.get(), r);
    return r;
}

Interval RangeAnalysis::Narrowed(Expr condition, bool holds, Expr e) {
    const bool lt = condition->Is(NodeKind::Lt) || condition->Is(NodeKind::Le);
    if (!lt) {
        return Of(e);
    }
    Expr a = condition->operand(0);
    Expr b = condition->operand(1);
    const Interval ra = Of(a);
    const Interval rb = Of(b);
    RangeAnalysis narrowed;
    // a <= b bounds a above by b's maximum and b below by a's minimum; a >= b the converse.
    if (holds) {
        narrowed.memo_[a.get()] = {ra.lo, std::min(ra.hi, rb.hi)};
        narrowed.memo_[b.get()] = {std::max(rb.lo, ra.lo), rb.hi};
    } else {
        narrowed.memo_[a.get()] = {std::max(ra.lo, rb.lo), ra.hi};
        narrowed.memo_[b.get()] = {rb.lo, std::min(rb.hi, ra.hi)};
    }
    if (narrowed.memo_[a.get()].lo > narrowed.memo_[a.get()].hi
        || narrowed.memo_[b.get()].lo > narrowed.memo_[b.get()].hi) {
        return Of(e); // the side is never taken; keep the plain bound rather than an empty one
    }
    return narrowed.Of(e);
}

Interval RangeAnalysis::Compute(Expr e) {
    const auto op = [&](std::size_t i) { return Of(e->operand(i)); };
    constexpr double pi = std::numbers::pi;
    switch (e->kind()) {
    case NodeKind::Literal:
        return Point(e->value().ToDouble());
    case NodeKind::Constant:
        return Point(pi);
    case NodeKind::Uniform:
        return {0, 1};
    case NodeKind::Add: {
        Interval sum = Point(0);
        for (Expr x : e->operands()) {
            sum = Plus(sum, Of(x));
        }
        return sum;
    }
    case NodeKind::Mul: {
        Interval prod = Point(1);
        for (Expr x : e->operands()) {
            prod = Times(prod, Of(x));
        }
        return prod;
    }
    case NodeKind::Pow:
        if (e->operand(1)->IsLiteral()) {
            return Power(op(0), e->operand(1)->value());
        }
        // A non-negative base to any power is non-negative (0^-k is +inf, still >= 0).
        return op(0).lo >= 0 ? Interval{0, kInf} : kAll;
    case NodeKind::Exp:
        return Monotone(op(0), [](double x) { return std::exp(x); });
    case NodeKind::Log:
        // log 0 = -inf bounds the logarithm of a non-negative argument (log(1 - u0)).
        return op(0).lo >= 0 ? Monotone(op(0), [](double x) { return std::log(x); }) : kAll;
    case NodeKind::Expm1:
        return Monotone(op(0), [](double x) { return std::expm1(x); });
    case NodeKind::Log1p:
        return op(0).lo >= -1 ? Monotone(op(0), [](double x) { return std::log1p(x); }) : kAll;
    case NodeKind::Sin:
    case NodeKind::Cos:
        return {-1, 1};
    case NodeKind::Asin:
        return {-pi / 2, pi / 2};
    case NodeKind::Acos:
        return {0, pi};
    case NodeKind::Atan:
        return Monotone(op(0), [](double x) { return std::atan(x); });
    case NodeKind::Atan2:
        return op(0).lo >= 0 ? Interval{0, pi} : Interval{-pi, pi};
    case NodeKind::Abs: {
        const Interval a = op(0);
        if (a.lo >= 0) {
            return a;
        }
        if (a.hi <= 0) {
            return {-a.hi, -a.lo};
        }
        return {0, std::max(-a.lo, a.hi)};
    }
    case NodeKind::Sign:
        return {-1, 1};
    case NodeKind::Min:
        return {std::min(op(0).lo, op(1).lo), std::min(op(0).hi, op(1).hi)};
    case NodeKind::Max:
        return {std::max(op(0).lo, op(1).lo), std::max(op(0).hi, op(1).hi)};
    case NodeKind::Select: {
        // Each side is bounded where it is taken: in select(a < b, s, t), s sees a <= b and t
        // sees a >= b (closed bounds, as everywhere here).
        Interval taken = Narrowed(e->operand(0), true, e->operand(1));
        Interval other = Narrowed(e->operand(0), false, e->operand(2));
        return {std::min(taken.lo, other.lo), std::max(taken.hi, other.hi)};
    }
    case NodeKind::Dot:
        return e->operand(0) == e->operand(1) ? Interval{0, kInf} : kAll;
    default:
        return kAll;
    }
}

} // namespace aether::symbolic
