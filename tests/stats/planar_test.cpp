// The closed-form disk and triangle strategies pass every planar check.
#include "closed_form.h"
#include "planar_checks.h"
#include "require.h"

#include <catch2/catch.hpp>

#include <numbers>

using namespace aether::stats;

TEST_CASE("uniform disk") {
    PlanarCheckOptions o = PlanarDoublePrecision();
    o.seed = 31;
    PlanarRegion disk = UnitDiskRegion();
    PlanarStrategy s = UniformDisk();
    for (const CheckResult& r : RunPlanarChecks(s, disk, o))
        AETHER_CHECK_PASSES(r);
    AETHER_CHECK_PASSES(CheckClosedForm(
        s, disk, [](Vec2d p) { return p.x * p.x + p.y * p.y <= 1 ? 1 / std::numbers::pi : 0; }, o));
}

TEST_CASE("uniform triangle") {
    // A skewed triangle off every axis, so no coordinate of the space is special.
    Vec3d v0{0.3, -1.2, 2}, v1{2.5, 0.4, 1.1}, v2{-0.7, 1.9, 3.3};
    PlanarCheckOptions o = PlanarDoublePrecision();
    o.seed = 32;
    PlanarRegion triangle = UnitTriangleRegion();
    PlanarStrategy s = TriangleInBarycentrics(UniformTriangle(v0, v1, v2), v0, v1, v2);
    for (const CheckResult& r : RunPlanarChecks(s, triangle, o))
        AETHER_CHECK_PASSES(r);
    // In barycentrics the density is 1/area times the Jacobian 2 area: 2 on the unit triangle.
    AETHER_CHECK_PASSES(CheckClosedForm(
        s, triangle, [](Vec2d b) { return b.x >= 0 && b.y >= 0 && b.x + b.y <= 1 ? 2.0 : 0.0; },
        o));
}
