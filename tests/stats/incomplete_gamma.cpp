// The series and Lentz's continued fraction of Numerical Recipes (3rd ed., 6.2), each used on the
// side of x = a + 1 where it converges fast, and each giving the smaller of P and Q directly, so
// tiny p-values keep their relative precision. Both converge in O(sqrt(a)) terms; the iteration
// cap is far above that for the thousands of degrees of freedom a chi-square grid has.
#include "incomplete_gamma.h"

#include <cmath>
#include <limits>

namespace aether::stats {
namespace {

constexpr int kMaxIterations = 1'000'000;
constexpr double kEpsilon = 1e-15;

// exp(-x) x^a / Gamma(a), in logarithms so large a and x do not overflow.
double Prefactor(double a, double x) {
    return std::exp(-x + a * std::log(x) - std::lgamma(a));
}

// P(a, x) by its series; for x < a + 1.
double SeriesP(double a, double x) {
    double term = 1 / a, sum = term;
    for (int n = 1; n < kMaxIterations; ++n) {
        term *= x / (a + n);
        sum += term;
        if (std::abs(term) < std::abs(sum) * kEpsilon)
            break;
    }
    return sum * Prefactor(a, x);
}

// Q(a, x) by its continued fraction (modified Lentz); for x >= a + 1.
double ContinuedFractionQ(double a, double x) {
    constexpr double tiny = std::numeric_limits<double>::min() / kEpsilon;
    double b = x + 1 - a, c = 1 / tiny, d = 1 / b, h = d;
    for (int i = 1; i < kMaxIterations; ++i) {
        double an = -i * (i - a);
        b += 2;
        d = an * d + b;
        if (std::abs(d) < tiny)
            d = tiny;
        c = b + an / c;
        if (std::abs(c) < tiny)
            c = tiny;
        d = 1 / d;
        double delta = d * c;
        h *= delta;
        if (std::abs(delta - 1) < kEpsilon)
            break;
    }
    return Prefactor(a, x) * h;
}

} // namespace

double RegularizedGammaP(double a, double x) {
    if (!(a > 0) || !(x >= 0))
        return std::numeric_limits<double>::quiet_NaN();
    if (x == 0)
        return 0;
    return x < a + 1 ? SeriesP(a, x) : 1 - ContinuedFractionQ(a, x);
}

double RegularizedGammaQ(double a, double x) {
    if (!(a > 0) || !(x >= 0))
        return std::numeric_limits<double>::quiet_NaN();
    if (x == 0)
        return 1;
    return x < a + 1 ? 1 - SeriesP(a, x) : ContinuedFractionQ(a, x);
}

double ChiSquarePValue(double statistic, double dof) {
    return RegularizedGammaQ(dof / 2, statistic / 2);
}

} // namespace aether::stats
