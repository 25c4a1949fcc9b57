// What the direction and planar checks of PDFOnSupport share: the density without the
// membership test against pdf at the strategy's own samples (where the caller's promise holds)
// and at the samples from the corners of the unit square.
#pragma once

#include "check_result.h"
#include "format.h"
#include "rng.h"
#include "vec.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>

namespace aether::stats::detail {

// `at(sample)` reads a sample's point. Both densities are evaluated at the same point, so only
// their arithmetic differs (the guard aside): `tolerance` is the sampled density's, with no
// allowance for the rounding of the point.
template <class Strategy, class At>
CheckResult CompareOnSupport(const Strategy& strategy, double tolerance, uint64_t seed, At at) {
    CheckResult r;
    r.check = "pdf on support";
    r.strategy = strategy.name;
    r.threshold = tolerance;
    PCG32 rng(seed);
    double worst = 0;
    int bad = 0;
    const auto compare = [&](Vec2d u) {
        const auto s = strategy.sample(u);
        if (!s || !(s->pdf > 0))
            return;
        const double full = strategy.pdf(at(*s)), on = strategy.pdfOnSupport(at(*s));
        if (!std::isfinite(on) || !(on >= 0)) {
            if (bad++ == 0)
                r.message = Format("u = (%.17g, %.17g): pdf %.6g, on the support %.6g; ", u.x, u.y,
                                   full, on);
            return;
        }
        if (full > 0)
            worst = std::max(worst, std::abs(on - full) / full);
    };
    for (int i = 0; i < 100'000; ++i)
        compare(rng.Next2D());
    const double edges[] = {0, 1e-12, 1 - 1e-7, 1};
    for (double a : edges)
        for (double b : edges)
            compare({a, b});
    r.statistic = worst;
    r.message += Format("worst relative difference %.3g, %.0f non-finite or negative", worst, bad);
    r.passed = bad == 0 && worst <= tolerance;
    return r;
}

} // namespace aether::stats::detail
