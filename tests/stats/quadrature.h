// Integration of densities over grid cells: adaptive Simpson (the expected counts of the
// chi-square test and the normalisation check) and a fixed trapezoid rule (only to show why the
// adaptive rule is needed: it misses sharp lobes).
#pragma once

#include <cstdint>
#include <functional>

namespace aether::stats {

struct SimpsonOptions {
    // Absolute error allowed over the whole integration domain. Probabilities of cells are
    // integrated to 1e-9 so that with 10^6 samples an expected count is off by at most 10^-3,
    // far below the Poisson noise (>= sqrt(5)) of any cell the chi-square test keeps.
    double absTolerance = 1e-9;
    // Error allowed on each interval relative to its integral, whichever bound is larger. A
    // density computed in float carries rounding of ~1e-7 of its value (more where a sharp lobe
    // amplifies it); beneath that Simpson's error estimate measures the rounding, not the rule,
    // and bisection never converges (the budget runs out and intervals not yet refined are taken
    // as they stand). 1e-6 of each interval bounds the relative error of a sum of them (the
    // integrands are non-negative) by 1e-6: an expected count N is off by 1e-6 N, far below its
    // Poisson noise sqrt(N) for any N < 10^12.
    double relTolerance = 1e-6;
    // Each interval is split at least this often, so a lobe narrower than a cell but wider than
    // 1/2^minDepth of it is seen before the error estimate is trusted.
    int minDepth = 3;
    // Deepest bisection: 2^-18 of a cell resolves Beckmann lobes down to alpha = 0.01 at the pole
    // (width ~ alpha^2 / 2 = 5e-5 in cos theta against a cell of 0.04).
    int maxDepth = 18;
};

// Caps the work of one integration; once spent, every interval is accepted as it stands.
struct QuadratureBudget {
    int64_t maxEvaluations = 200'000'000;
    int64_t evaluations = 0;
    bool Exhausted() const { return evaluations >= maxEvaluations; }
};

using Integrand1D = std::function<double(double)>;
using Integrand2D = std::function<double(double x, double y)>;

// Integral of f over [a, b].
double AdaptiveSimpson(const Integrand1D& f, double a, double b, const SimpsonOptions& options,
                       QuadratureBudget& budget);

// Integral of f over x in [x0, x1], y in [yLow(x), yHigh(x)] (nested: an adaptive integral in
// y at every node of the adaptive integral in x, as pbrt-v4's AdaptiveSimpson2D).
double AdaptiveSimpson2D(const Integrand2D& f, double x0, double x1,
                         const std::function<double(double)>& yLow,
                         const std::function<double(double)>& yHigh, const SimpsonOptions& options,
                         QuadratureBudget& budget);

// The same over a rectangle.
double AdaptiveSimpson2D(const Integrand2D& f, double x0, double x1, double y0, double y1,
                         const SimpsonOptions& options, QuadratureBudget& budget);

// Trapezoid rule on n x n nodes of the rectangle (Mitsuba's chi2.py default integrates each cell
// on a fixed grid of this kind).
double Trapezoid2D(const Integrand2D& f, double x0, double x1, double y0, double y1, int n);

} // namespace aether::stats
