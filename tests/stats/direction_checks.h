// The checks of a DirectionStrategy (REFERENCE-style T1-T5, T10 and closed forms): each returns
// a CheckResult; RunDirectionChecks runs all but the closed-form comparison.
#pragma once

#include "check_result.h"
#include "chi_square.h"
#include "sphere_grid.h"
#include "strategy_under_test.h"

#include <cstdint>
#include <functional>
#include <vector>

namespace aether::stats {

struct DirectionCheckOptions {
    uint64_t seed = 1;
    // 10^6 samples per chi-square test (pbrt-v4 and Mitsuba): enough for ~10^2 samples per
    // cell of a smooth density on the 100 x 50 grid.
    int64_t sampleCount = 1'000'000;
    SphereGrid grid;
    CellIntegrationOptions integration;
    double significance = DefaultSignificance();

    // The sampler may reject: then the pdf integrates to the acceptance rate (< 1), and the
    // chi-square test counts rejections as a cell of its own with expected mass 1 - integral.
    bool mayReject = false;
    // |integral - 1| bound: the quadrature is accurate to ~1e-6 over the sphere, so 1e-3 leaves
    // room for it while catching any density off by more than 0.1%.
    double normalisationTolerance = 1e-3;
    // Reported pdf against pdf(x), relative: float strategies carry ~1e-7 relative error per
    // operation and a few dozen operations; 1e-5 allows that. Doubles: see DoublePrecision.
    // Beyond the arithmetic, the returned x is the exact sample rounded (pointRounding): the
    // sampler's density belongs to the exact point, pdf(x) to the rounded one, and no code can
    // make them agree better than the density's sensitivity to moving x by that much (a sharp
    // lobe's tail: |grad log pdf| ~ 300 per radian at alpha = 0.01, 2e-5 per float ulp). That
    // propagated rounding is allowed on top of the tolerance, measured at each sample.
    double samplePdfTolerance = 1e-5;
    // Round trip |u' - u| (max norm) for float strategies, on top of the rounding of x
    // propagated to u (pointRounding / the least singular value of the map's Jacobian): near
    // a lobe's axis at alpha = 0.01 an ulp of x is 1e-5 of the azimuth u1. No inverse of the
    // rounded point can do better; away from such points the allowance is negligible.
    double inverseTolerance = 1e-5;
    // |x - exact sample| for a returned unit vector: half an ulp per component after a forward
    // map of a few operations, taken as 4 ulps of float (DoublePrecision: of double).
    double pointRounding = 0x1p-22;
    // Where the sampler may land; empty = the whole sphere. Outside it the pdf must be exactly 0.
    std::function<bool(Vec3d)> inSupport;
};

// Tolerances for strategies evaluated in double precision: ~1e-16 per operation, amplified by
// the conditioning of the lobe (1/alpha^2 = 10^4 at alpha = 0.01) stays well below these.
DirectionCheckOptions DoublePrecision(DirectionCheckOptions options = {});

// T1: histogram of sampleCount samples against cell integrals of pdf, Pearson with pooling.
CheckResult ChiSquareTest(const DirectionStrategy& strategy, const DirectionCheckOptions& options);
// T4: integral of pdf over the sphere by adaptive quadrature on the chi-square grid.
CheckResult CheckNormalization(const DirectionStrategy& strategy,
                               const DirectionCheckOptions& options);
// T3: the pdf reported with each sample equals pdf(x) there.
CheckResult CheckSamplePDF(const DirectionStrategy& strategy, const DirectionCheckOptions& options);
// T2: invert(sample(u)) contains u; every preimage in [0, 1]^2 maps back to x.
CheckResult CheckInverse(const DirectionStrategy& strategy, const DirectionCheckOptions& options);
// T5: pdf = 0 outside the support, pdf >= 0 everywhere, over points covering the whole sphere.
CheckResult CheckSupport(const DirectionStrategy& strategy, const DirectionCheckOptions& options);
// T10: finite samples and densities at the corners of the unit square and grazing directions.
CheckResult CheckFinite(const DirectionStrategy& strategy, const DirectionCheckOptions& options);
// The density on the support (no membership test) equals pdf at the strategy's samples and
// is finite at those from the corners of the unit square.
CheckResult CheckPdfOnSupport(const DirectionStrategy& strategy,
                              const DirectionCheckOptions& options);
// pdf against a closed form, relative error < tolerance, at uniform points and at samples.
CheckResult CheckClosedForm(const DirectionStrategy& strategy,
                            const std::function<double(Vec3d)>& closedForm,
                            const DirectionCheckOptions& options, double tolerance = 1e-4);

std::vector<CheckResult> RunDirectionChecks(const DirectionStrategy& strategy,
                                            const DirectionCheckOptions& options);

} // namespace aether::stats
