// The regularized incomplete gamma functions, for chi-square p-values.
#pragma once

namespace aether::stats {

// P(a, x) = gamma(a, x) / Gamma(a) and Q = 1 - P, for a > 0, x >= 0.
double RegularizedGammaP(double a, double x);
double RegularizedGammaQ(double a, double x);

// Probability that a chi-square variable with dof degrees of freedom exceeds statistic.
double ChiSquarePValue(double statistic, double dof);

} // namespace aether::stats
