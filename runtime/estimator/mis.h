// Multiple importance sampling weights (Veach 1997, §9.2) over any number of strategies.
// Densities are passed already multiplied by their strategies' sample counts, all in the same
// measure; each weight family sums to 1 over the strategies whose density is nonzero.
#pragma once

#include "estimator/estimator.h"
#include "math/rgb.h"

#include <cassert>
#include <cmath>
#include <cstddef>
#include <span>

namespace aether::rt {

enum class MisHeuristic {
    Balance, // q_i / Σ q_k
    Power,   // q_i^β / Σ q_k^β with β = 2
    Cutoff,  // balance over the strategies with q_k ≥ α max q, α = kMisCutoffAlpha
    Maximum, // 1 for the (first) strategy with the largest density, 0 for the others
};

inline constexpr float kMisCutoffAlpha = 0.1f;

inline float BalanceHeuristic(int nf, float fPdf, int ng, float gPdf) {
    const float f = nf * fPdf, g = ng * gPdf;
    return f == 0 ? 0.0f : f / (f + g);
}

inline float PowerHeuristic(int nf, float fPdf, int ng, float gPdf) {
    const float f = nf * fPdf, g = ng * gPdf;
    if (f == 0) {
        return 0;
    }
    // Ratios first: squaring a large density would overflow where the weight is near 1.
    const float r = g / f;
    return 1 / (1 + r * r);
}

// Weight of strategy `chosen` among the densities `pdfs` (finite, non-negative) at one sample.
inline float MisWeight(MisHeuristic heuristic, std::span<const float> pdfs, std::size_t chosen) {
    const float qi = pdfs[chosen];
    if (!(qi > 0)) {
        return 0;
    }
    float qMax = 0;
    std::size_t argMax = 0;
    for (std::size_t k = 0; k < pdfs.size(); ++k) {
        if (pdfs[k] > qMax) {
            qMax = pdfs[k];
            argMax = k;
        }
    }
    float sum = 0;
    switch (heuristic) {
    case MisHeuristic::Balance:
        for (float q : pdfs) {
            sum += q / qMax;
        }
        return (qi / qMax) / sum;
    case MisHeuristic::Power:
        for (float q : pdfs) {
            sum += (q / qMax) * (q / qMax);
        }
        return (qi / qMax) * (qi / qMax) / sum;
    case MisHeuristic::Cutoff:
        if (qi < kMisCutoffAlpha * qMax) {
            return 0;
        }
        for (float q : pdfs) {
            sum += q >= kMisCutoffAlpha * qMax ? q / qMax : 0.0f;
        }
        return (qi / qMax) / sum;
    case MisHeuristic::Maximum:
        return chosen == argMax ? 1.0f : 0.0f;
    }
    return 0;
}

// The multi-sample MIS estimate over N strategies with one sample x_i each (Veach's
// F = Σ_i w_i(x_i) f(x_i) / p_i(x_i)): f[i] is the integrand at x_i and pdfs the N × N
// densities, row i holding every strategy's density at x_i (row-major). Samples of density 0
// contribute 0; non-finite ones are dropped and counted in stats.
inline Rgb Combine(MisHeuristic heuristic, std::span<const Rgb> f, std::span<const float> pdfs,
                   EstimatorStats& stats) {
    const std::size_t n = f.size();
    assert(pdfs.size() == n * n);
    Rgb sum(0);
    for (std::size_t i = 0; i < n; ++i) {
        const std::span<const float> row = pdfs.subspan(i * n, n);
        sum += EstimateWeighted(f[i], row[i], MisWeight(heuristic, row, i), stats);
    }
    return sum;
}

} // namespace aether::rt
