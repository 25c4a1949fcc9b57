// The Monte Carlo estimator f / p of one sample, with the degenerate cases made explicit: a
// sample of density 0 contributes 0 (it cannot have been drawn, so its integrand is never
// divided by 0), and a non-finite result is dropped and counted, never splatted into the film.
#pragma once

#include "math/rgb.h"

#include <cmath>
#include <cstdint>

namespace aether::rt {

// Per-thread counters; merged with += after a render and reported in its summary.
struct EstimatorStats {
    std::uint64_t samples = 0;
    std::uint64_t zeroPdf = 0;   // samples with p = 0 (contributed 0)
    std::uint64_t nonFinite = 0; // NaN, infinite or negative-density results (contributed 0)

    EstimatorStats& operator+=(const EstimatorStats& o) {
        samples += o.samples;
        zeroPdf += o.zeroPdf;
        nonFinite += o.nonFinite;
        return *this;
    }
};

inline bool IsFinite(Rgb c) {
    return std::isfinite(c.r) && std::isfinite(c.g) && std::isfinite(c.b);
}

// f / pdf, or 0 where pdf is 0 or the quotient is not finite (then counted in stats).
inline Rgb Estimate(Rgb f, float pdf, EstimatorStats& stats) {
    ++stats.samples;
    if (pdf == 0) {
        ++stats.zeroPdf;
        return Rgb(0);
    }
    const Rgb value = f / pdf;
    if (!IsFinite(value) || !std::isfinite(pdf) || pdf < 0) {
        ++stats.nonFinite;
        return Rgb(0);
    }
    return value;
}

// An MIS-weighted estimate: weight · f / pdf with the same rules.
inline Rgb EstimateWeighted(Rgb f, float pdf, float misWeight, EstimatorStats& stats) {
    const Rgb value = Estimate(f, pdf, stats);
    return misWeight == 0 ? Rgb(0) : value * misWeight;
}

} // namespace aether::rt
