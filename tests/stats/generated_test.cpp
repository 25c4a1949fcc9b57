// The standard library as aethc generates it through every check of the harness, against the
// closed forms of REFERENCE §3 (reference_pdfs.h). Built twice, against the f32 and the f64
// generated code (namespace aeth::generated either way), with the harness's tolerances for
// that precision. The (phi, theta) parametrisation of the sphere is not here: its density is
// infinite at the poles, where the harness's cell quadrature evaluates it.
#include "direction_checks.h"
#include "disk.h"
#include "generated_adapters.h"
#include "hemisphere.h"
#include "planar_checks.h"
#include "reference_pdfs.h"
#include "require.h"
#include "sphere.h"
#include "triangle.h"

#include <catch2/catch.hpp>

#include <numbers>
#include <type_traits>

using namespace aether::stats;
using generated::Area;
using generated::Direction;
using generated::Planar;

namespace {

namespace g = aeth::generated;
constexpr bool kDouble = std::is_same_v<g::Float, double>;

// The generated functions of one strategy, with its parameters bound by the lambda captures.
#define AETHER_DIRECTION(NS, NAME, ...)                                                            \
    Direction<NS::Float, NS::Vec2, NS::Vec3>(                                                      \
        #NS " " #NAME, [=](NS::Vec2 u) { return NS::Sample##NAME(u __VA_OPT__(, ) __VA_ARGS__); }, \
        [=](NS::Vec3 x) { return NS::NAME##PDF(x __VA_OPT__(, ) __VA_ARGS__); },                   \
        [=](NS::Vec3 x, NS::Vec2* u) {                                                             \
            return NS::Invert##NAME(x, __VA_ARGS__ __VA_OPT__(, ) u);                              \
        })

// Float code: the harness's default (float) tolerances; double code: its double ones.
DirectionCheckOptions Options(uint64_t seed, std::function<bool(Vec3d)> support = {}) {
    DirectionCheckOptions o = kDouble ? DoublePrecision() : DirectionCheckOptions{};
    o.seed = seed;
    o.inSupport = std::move(support);
    return o;
}

void RequireAll(const DirectionStrategy& s, const DirectionCheckOptions& o,
                const std::function<double(Vec3d)>& closedForm) {
    for (const CheckResult& r : RunDirectionChecks(s, o))
        AETHER_CHECK_PASSES(r);
    AETHER_CHECK_PASSES(CheckClosedForm(s, closedForm, o));
}

bool Upper(Vec3d x) {
    return x.z >= 0;
}

} // namespace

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
        [](g::Vec2 p, g::Vec2* u) { return g::InvertUniformDisk(p, u); });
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
        [=](g::Vec3 p, g::Vec2* u) { return g::InvertUniformTriangle(p, a0, a1, a2, u); });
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
