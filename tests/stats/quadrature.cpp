#include "quadrature.h"

#include <algorithm>
#include <cmath>

namespace aether::stats {
namespace {

struct Simpson {
    const Integrand1D& f;
    const SimpsonOptions& options;
    QuadratureBudget& budget;

    double Eval(double x) {
        ++budget.evaluations;
        return f(x);
    }

    // Integral over [a, b] given f at a, (a + b) / 2, b and the Simpson estimate `whole`.
    double Recurse(double a, double b, double fa, double fm, double fb, double whole, double eps,
                   int depth) {
        double m = (a + b) / 2, lm = (a + m) / 2, rm = (m + b) / 2;
        double flm = Eval(lm), frm = Eval(rm);
        double left = (m - a) / 6 * (fa + 4 * flm + fm), right = (b - m) / 6 * (fm + 4 * frm + fb);
        double delta = left + right - whole;
        // 15 = 2^4 - 1: Richardson's estimate of the error of the refined sum for a rule of
        // order 4.
        bool converged =
            std::abs(delta) <= 15 * std::max(eps, options.relTolerance * std::abs(left + right));
        if (depth >= options.maxDepth || budget.Exhausted()
            || (depth >= options.minDepth && converged))
            return left + right + delta / 15;
        return Recurse(a, m, fa, flm, fm, left, eps / 2, depth + 1)
               + Recurse(m, b, fm, frm, fb, right, eps / 2, depth + 1);
    }
};

} // namespace

double AdaptiveSimpson(const Integrand1D& f, double a, double b, const SimpsonOptions& options,
                       QuadratureBudget& budget) {
    if (!(b > a))
        return 0;
    Simpson s{f, options, budget};
    double fa = s.Eval(a), fm = s.Eval((a + b) / 2), fb = s.Eval(b);
    return s.Recurse(a, b, fa, fm, fb, (b - a) / 6 * (fa + 4 * fm + fb), options.absTolerance, 0);
}

double AdaptiveSimpson2D(const Integrand2D& f, double x0, double x1,
                         const std::function<double(double)>& yLow,
                         const std::function<double(double)>& yHigh, const SimpsonOptions& options,
                         QuadratureBudget& budget) {
    if (!(x1 > x0))
        return 0;
    // The inner integrals are summed with weights of total x1 - x0, so each gets the outer
    // tolerance per unit length, a tenth of it so inner errors do not mislead the outer test.
    SimpsonOptions inner = options;
    inner.absTolerance = options.absTolerance / (10 * (x1 - x0));
    auto g = [&](double x) {
        return AdaptiveSimpson([&](double y) { return f(x, y); }, yLow(x), yHigh(x), inner, budget);
    };
    return AdaptiveSimpson(g, x0, x1, options, budget);
}

double AdaptiveSimpson2D(const Integrand2D& f, double x0, double x1, double y0, double y1,
                         const SimpsonOptions& options, QuadratureBudget& budget) {
    auto low = [y0](double) { return y0; };
    auto high = [y1](double) { return y1; };
    return AdaptiveSimpson2D(f, x0, x1, low, high, options, budget);
}

double Trapezoid2D(const Integrand2D& f, double x0, double x1, double y0, double y1, int n) {
    double sum = 0;
    for (int i = 0; i < n; ++i) {
        double x = x0 + (x1 - x0) * i / (n - 1), wx = (i == 0 || i == n - 1) ? 0.5 : 1;
        for (int j = 0; j < n; ++j) {
            double y = y0 + (y1 - y0) * j / (n - 1), wy = (j == 0 || j == n - 1) ? 0.5 : 1;
            sum += wx * wy * f(x, y);
        }
    }
    return sum * (x1 - x0) * (y1 - y0) / ((n - 1) * (n - 1));
}

} // namespace aether::stats
