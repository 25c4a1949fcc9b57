// The sampling/ modules of the standard library as aethc generates them through every check of
// the harness, against the closed forms of REFERENCE §3 (reference_pdfs.h). Built twice, against
// the f32 and the f64 generated code (namespace aeth::generated either way), with the harness's
// tolerances for that precision. The (phi, theta) parametrisation of the sphere is not here: its
// density is infinite at the poles, where the harness's cell quadrature evaluates it.
#include "camera.h"
#include "disk.h"
#include "generated_common.h"
#include "reference_pdfs.h"
#include "sphere.h"
#include "sphere_light.h"
#include "triangle.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <string>

using namespace aether::stats;
using namespace aether::stats::generated;

TEST_CASE("generated uniform hemisphere") {
    RequireAll(AETHER_DIRECTION(g, UniformHemisphere), Options(101, Upper),
               reference::UniformHemisphere);
}

TEST_CASE("generated cosine hemisphere") {
    RequireAll(AETHER_DIRECTION(g, CosineHemisphere), Options(103, Upper), reference::Cosine);
}

TEST_CASE("generated uniform sphere") {
    RequireAll(AETHER_DIRECTION(g, UniformSphere), Options(105), reference::UniformSphere);
}

TEST_CASE("generated uniform cone") {
    for (const double cosMax : {0.5, 0.99}) {
        const auto inCone = [cosMax](Vec3d x) { return x.z >= cosMax; };
        const auto closed = [cosMax](Vec3d x) { return reference::Cone(x, cosMax); };
        const g::Float c = g::Float(cosMax);
        RequireAll(AETHER_DIRECTION(g, UniformCone, c), Options(107, inCone), closed);
    }
}

TEST_CASE("generated uniform disk") {
    const auto closed = [](Vec2d p) {
        return p.x * p.x + p.y * p.y <= 1 ? 1 / std::numbers::pi : 0;
    };
    PlanarCheckOptions o = kDouble ? PlanarDoublePrecision() : PlanarCheckOptions{};
    o.seed = 111;
    PlanarStrategy s = Planar<g::Float, g::Vec2>(
        "UniformDisk", [](g::Vec2 u) { return g::SampleUniformDisk(u); },
        [](g::Vec2 p) { return g::UniformDiskPDF(p); },
        [](g::Vec2 p, g::Vec2* u) { return g::InvertUniformDisk(p, u); },
        [](g::Vec2 p) { return g::UniformDiskPDFOnSupport(p); });
    for (const CheckResult& r : RunPlanarChecks(s, UnitDiskRegion(), o))
        AETHER_CHECK_PASSES(r);
    AETHER_CHECK_PASSES(CheckClosedForm(s, UnitDiskRegion(), closed, o));
}

TEST_CASE("generated uniform triangle") {
    const Vec3d v0{0.3, -1.2, 2}, v1{2.5, 0.4, 1.1}, v2{-0.7, 1.9, 3.3};
    // In barycentrics the density is 1/area times the Jacobian 2 area: 2 on the unit triangle.
    const auto closed = [](Vec2d b) { return b.x >= 0 && b.y >= 0 && b.x + b.y <= 1 ? 2.0 : 0.0; };
    using F = g::Float;
    const g::Vec3 a0{F(v0.x), F(v0.y), F(v0.z)}, a1{F(v1.x), F(v1.y), F(v1.z)},
        a2{F(v2.x), F(v2.y), F(v2.z)};
    AreaStrategy t = Area<g::Float, g::Vec2, g::Vec3>(
        "UniformTriangle", [=](g::Vec2 u) { return g::SampleUniformTriangle(u, a0, a1, a2); },
        [=](g::Vec3 p) { return g::UniformTrianglePDF(p, a0, a1, a2); },
        [=](g::Vec3 p, g::Vec2* u) { return g::InvertUniformTriangle(p, a0, a1, a2, u); },
        [=](g::Vec3 p) { return g::UniformTrianglePDFOnSupport(p, a0, a1, a2); });
    PlanarCheckOptions o = kDouble ? PlanarDoublePrecision() : PlanarCheckOptions{};
    o.seed = 113;
    if (!kDouble) {
        // u1 = b2 / sqrt(u0) amplifies the rounding of b2 (~1e-7 of the vertices' scale, ~3
        // here) by 1 / sqrt(u0), up to 32 at the harness's u0 >= 1e-3: ~1e-5, measured
        // 1.23e-5. 3e-5 still catches any inverse that is wrong rather than rounded.
        o.inverseTolerance = 3e-5;
    }
    PlanarStrategy s = TriangleInBarycentrics(t, v0, v1, v2);
    for (const CheckResult& r : RunPlanarChecks(s, UnitTriangleRegion(), o))
        AETHER_CHECK_PASSES(r);
    AETHER_CHECK_PASSES(CheckClosedForm(s, UnitTriangleRegion(), closed, o));
}

// Both branches' densities are 1 / pi. Two measure-zero sets remain special: on a diagonal
// |a| = |b| within the slack of the side check (1e-6 relative) both branches count, and the
// centre (a = b = 0, where the map has no Jacobian) has density 0, as any sample there would.
TEST_CASE("generated concentric disk") {
    static_assert(g::kConcentricDiskMaxPreimages <= kPreimageCapacity);
    const auto closed = [](Vec2d p) {
        return p.x * p.x + p.y * p.y <= 1 ? 1 / std::numbers::pi : 0;
    };
    PlanarCheckOptions o = PlanarOptions(115);
    // The density is 1 / pi on the disk and the cells are clipped to it, so depth 10 integrates
    // every cell of a correct density exactly.
    o.simpson.maxDepth = 10;
    RequireAll(AETHER_PLANAR(g, ConcentricDisk), UnitDiskRegion(), o, closed);
}

namespace {

PlanarRegion DiskRegion(double radius) {
    auto h = [radius](double x) { return std::sqrt(std::max(0.0, (radius - x) * (radius + x))); };
    return {"disk of radius " + std::to_string(radius),
            -radius,
            radius,
            -radius,
            radius,
            [h](double x) { return -h(x); },
            h};
}

void RequireThinLens(double radius, uint64_t seed) {
    const auto closed = [radius](Vec2d p) {
        return p.x * p.x + p.y * p.y <= radius * radius ? 1 / (std::numbers::pi * radius * radius)
                                                        : 0;
    };
    const g::Float r = g::Float(radius);
    PlanarStrategy s =
        InPlaneZ0(Named(AETHER_AREA(g, ThinLensPoint, r), "radius=" + std::to_string(radius)));
    RequireAll(s, DiskRegion(radius), PlanarOptions(seed), closed);
}

} // namespace

TEST_CASE("generated thin lens point, radius 2") {
    RequireThinLens(2, 117);
}
// The second polar branch, r = -hypot through atan2(-y, -x), passes the f32 round trip within
// ~5e-4 of the centre; its condition r(u) < 0 (lens_radius sqrt(u0) at the preimage) removes it.
TEST_CASE("generated thin lens point, radius 0.25") {
    RequireThinLens(0.25, 118);
}

TEST_CASE("generated sphere light point") {
    // Checked as the directions from the centre, where the density is 1 / (4 pi).
    const Vec3d center{0.5, -1, 0.25};
    for (const double radius : {0.25, 2.0}) {
        const g::Vec3 c = ToGenerated(center);
        const g::Float r = g::Float(radius);
        DirectionStrategy s = SphereInDirections(
            Named(AETHER_AREA(g, SphereLightPoint, c, r), "radius=" + std::to_string(radius)),
            center, radius);
        RequireAll(s, Options(119), reference::UniformSphere);
    }
}

namespace {

// The sphere 3 away from p: radius 2.4 subtends cos theta_max = 0.6, radius 0.3 gives
// sqrt(0.99), a narrow cone off every axis of the grid.
void RequireSphereLightCone(double radius, DirectionCheckOptions o) {
    const Vec3d p{0.5, -1, 0.25}, center{1.5, 1, 2.25};
    const std::array<Vec3d, 3> f = FrameAbout(Normalize(center - p));
    const g::Mat3 frame{ToGenerated(f[0]), ToGenerated(f[1]), ToGenerated(f[2])};
    const double cosMax = std::sqrt(1 - radius * radius / 9);
    o.inSupport = [f, cosMax](Vec3d x) { return Dot(x, f[2]) >= cosMax; };
    const auto closed = [f, cosMax](Vec3d x) {
        return reference::Cone({Dot(x, f[0]), Dot(x, f[1]), Dot(x, f[2])}, cosMax);
    };
    const g::Vec3 gp = ToGenerated(p), gc = ToGenerated(center);
    const g::Float r = g::Float(radius);
    DirectionStrategy s = Named(AETHER_DIRECTION(g, SphereLightCone, gp, gc, r, frame),
                                "radius=" + std::to_string(radius));
    RequireAll(s, o, closed);
}

} // namespace

TEST_CASE("generated sphere light cone, radius 2.4") {
    RequireSphereLightCone(2.4, Options(151));
}
// 1 - cos theta_max is written s / (1 + sqrt(1 - s)) and 1 - x . n as |x - n|^2 / 2, so
// neither the density nor u.x = (1 - x . n) / (1 - cos theta_max) cancels in f32 for this
// narrow cone (they did by ~1e-3 and 4.1e-5).
TEST_CASE("generated sphere light cone, radius 0.3") {
    RequireSphereLightCone(0.3, Options(153));
}
