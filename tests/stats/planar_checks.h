// The checks of a PlanarStrategy over a region of the plane: the chi-square test on a square
// grid over the region's bounding box (cells clipped to the region when integrating), the
// normalisation over the region, sample pdf, round trip, support, finiteness and closed form.
// Triangles in space are checked in barycentric coordinates through TriangleInBarycentrics.
#pragma once

#include "check_result.h"
#include "chi_square.h"
#include "quadrature.h"
#include "strategy_under_test.h"

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace aether::stats {

// x in [x0, x1], y in [yLow(x), yHigh(x)].
struct PlanarRegion {
    std::string name;
    double x0, x1, y0, y1; // bounding box
    std::function<double(double)> yLow, yHigh;
    bool Inside(Vec2d p) const;
};

PlanarRegion UnitDiskRegion();
// b1 >= 0, b2 >= 0, b1 + b2 <= 1.
PlanarRegion UnitTriangleRegion();

// An area strategy on triangle (v0, v1, v2) as a planar strategy in the barycentrics (b1, b2)
// of p = v0 + b1 (v1 - v0) + b2 (v2 - v0); its density is the area density times 2 * area.
PlanarStrategy TriangleInBarycentrics(const AreaStrategy& strategy, Vec3d v0, Vec3d v1, Vec3d v2);

struct PlanarCheckOptions {
    uint64_t seed = 1;
    int64_t sampleCount = 1'000'000; // as for directions
    // 64 x 64 cells over the bounding box: ~3200 inside the disk, ~2000 inside the triangle, so
    // 10^6 samples give ~300-500 per cell, like the sphere grid.
    int resolution = 64;
    SimpsonOptions simpson;
    double significance = DefaultSignificance();
    double normalisationTolerance = 1e-3; // as for directions
    double samplePdfTolerance = 1e-5;     // float; PlanarDoublePrecision tightens
    double inverseTolerance = 1e-5;
};

PlanarCheckOptions PlanarDoublePrecision(PlanarCheckOptions options = {});

CheckResult ChiSquareTest(const PlanarStrategy& strategy, const PlanarRegion& region,
                          const PlanarCheckOptions& options);
CheckResult CheckNormalization(const PlanarStrategy& strategy, const PlanarRegion& region,
                               const PlanarCheckOptions& options);
CheckResult CheckSamplePDF(const PlanarStrategy& strategy, const PlanarCheckOptions& options);
CheckResult CheckInverse(const PlanarStrategy& strategy, const PlanarCheckOptions& options);
// pdf = 0 outside the region (over its bounding box grown by half its size), >= 0 everywhere.
CheckResult CheckSupport(const PlanarStrategy& strategy, const PlanarRegion& region,
                         const PlanarCheckOptions& options);
CheckResult CheckFinite(const PlanarStrategy& strategy, const PlanarCheckOptions& options);
// The density on the support equals pdf at the strategy's samples (see direction_checks.h).
CheckResult CheckPdfOnSupport(const PlanarStrategy& strategy, const PlanarCheckOptions& options);
CheckResult CheckClosedForm(const PlanarStrategy& strategy, const PlanarRegion& region,
                            const std::function<double(Vec2d)>& closedForm,
                            const PlanarCheckOptions& options, double tolerance = 1e-4);

std::vector<CheckResult> RunPlanarChecks(const PlanarStrategy& strategy, const PlanarRegion& region,
                                         const PlanarCheckOptions& options);

} // namespace aether::stats
