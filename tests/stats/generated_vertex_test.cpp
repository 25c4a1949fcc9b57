// A vertex strategy written in the language (examples/integrators/path_uniform.aeth's
// uniform_bounce: a direction uniform on the hemisphere about the last vertex's shading normal,
// to the surface it reaches) as aethc generates it, in either precision, with the record of its
// ray cast held fixed: the plane z = 0. Its vertices are points of that plane, per unit area;
// seen from the origin as directions (the area density times d² / |cos θ'|) they go through the
// harness's direction checks, and the derived density is compared with the textbook one,
// (1 / 2π) |cos θ'| / d², at random configurations.
#include "direction_checks.h"
#include "path_uniform.h"
#include "require.h"
#include "rng.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>
#include <type_traits>

using namespace aether::stats;

namespace {

namespace c = aeth::generated;
constexpr bool kDouble = std::is_same_v<c::Float, double>;

c::Vec3 ToGenerated(Vec3d v) {
    return {c::Float(v.x), c::Float(v.y), c::Float(v.z)};
}
Vec3d ToDouble(c::Vec3 v) {
    return {double(v.x), double(v.y), double(v.z)};
}

struct Configuration {
    Vec3d origin;
    std::array<Vec3d, 3> frame; // tangent, bitangent, shading normal
    Vec3d planePoint, planeNormal;

    c::Mat3 Frame() const {
        return {ToGenerated(frame[0]), ToGenerated(frame[1]), ToGenerated(frame[2])};
    }
    double Pdf(Vec3d x) const {
        return double(c::UniformBouncePDF(ToGenerated(x), Frame(), ToGenerated(origin),
                                          ToGenerated(planePoint), ToGenerated(planeNormal)));
    }
    // The textbook density of x: 1 / 2π per solid angle in the hemisphere, times |cos θ'| / d².
    double Expected(Vec3d x) const {
        const Vec3d d = x - origin;
        const double r = Length(d);
        if (Dot(d, frame[2]) <= 0) {
            return 0;
        }
        return std::abs(Dot(planeNormal, d)) / (r * r * r) / (2 * std::numbers::pi);
    }
};

// From (0, 0, 1), the hemisphere about +x: the half of it below the horizon reaches the plane
// z = 0; the other half leaves (rejected samples), and points of the plane at x < 0 lie in the
// hemisphere not sampled, where the pdf must be 0.
const Configuration kTilted{{0, 0, 1}, {{{0, 1, 0}, {0, 0, 1}, {1, 0, 0}}}, {0, 0, 0}, {0, 0, 1}};

DirectionStrategy AsDirections(const Configuration& k) {
    DirectionStrategy s;
    s.name = "uniform_bounce onto z = 0 (directions from the origin)";
    const auto toDirection = [k](Vec3d x, double areaPdf) {
        const Vec3d d = x - k.origin;
        const double r2 = Dot(d, d);
        const Vec3d w = Normalize(d);
        return DirectionSample{w, areaPdf * r2 / std::abs(Dot(w, k.planeNormal))};
    };
    s.sample = [=](Vec2d u) -> std::optional<DirectionSample> {
        const auto r =
            c::SampleUniformBounce({c::Float(u.x), c::Float(u.y)}, k.Frame(), ToGenerated(k.origin),
                                   ToGenerated(k.planePoint), ToGenerated(k.planeNormal));
        if (!(r.pdf > 0)) {
            return std::nullopt; // the ray goes up, away from the plane
        }
        return toDirection(ToDouble(r.x), double(r.pdf));
    };
    // The direction's point on the plane, where the ray reaches it (t > 0 from z = 1).
    s.pdf = [=](Vec3d w) {
        if (!(w.z < 0)) {
            return 0.0;
        }
        const double t = -1 / w.z;
        const Vec3d x = k.origin + t * w;
        return k.Pdf(x) * t * t / std::abs(w.z);
    };
    s.invert = [=](Vec3d w, Vec2d* u) {
        if (!(w.z < 0)) {
            return 0;
        }
        const Vec3d x = k.origin + (-1 / w.z) * w;
        c::Vec2 preimages[c::kUniformBounceMaxPreimages];
        const int n = c::InvertUniformBounce(ToGenerated(x), k.Frame(), ToGenerated(k.origin),
                                             ToGenerated(k.planePoint), ToGenerated(k.planeNormal),
                                             preimages);
        for (int i = 0; i < n; ++i) {
            u[i] = {double(preimages[i].x), double(preimages[i].y)};
        }
        return n;
    };
    return s;
}

} // namespace

TEST_CASE("generated vertex strategy: a uniform bounce onto a plane") {
    DirectionCheckOptions o = kDouble ? DoublePrecision() : DirectionCheckOptions{};
    o.seed = 301;
    o.mayReject = true;
    o.inSupport = [](Vec3d w) { return w.x >= 0 && w.z <= 0; };
    const DirectionStrategy s = AsDirections(kTilted);
    for (const CheckResult& r : RunDirectionChecks(s, o))
        AETHER_CHECK_PASSES(r);
    // In directions: 1 / 2π on the quarter of the sphere that is sampled and reaches the plane.
    AETHER_CHECK_PASSES(CheckClosedForm(
        s, [](Vec3d w) { return w.x > 0 && w.z < 0 ? 0.5 / std::numbers::pi : 0.0; }, o));
}

TEST_CASE("generated vertex strategy: derived density against the textbook one") {
    // 10^5 random configurations (origin, frame, plane) and points of the plane. Points within
    // 0.05 of grazing either hemisphere or the plane are left out: there the guard decides or
    // cos θ' cancels, and a rounding of x moves the density by more than it measures. Elsewhere
    // the density is a few dozen operations: relative 1e-5 in float (~1e-7 each), 1e-12 in
    // double.
    const double tolerance = kDouble ? 1e-12 : 1e-5;
    PCG32 rng(302);
    const auto uniform = [&](double lo, double hi) { return lo + (hi - lo) * rng.NextDouble(); };
    const auto direction = [&] {
        const double z = uniform(-1, 1), phi = uniform(0, 2 * std::numbers::pi);
        const double r = std::sqrt(1 - z * z);
        return Vec3d{r * std::cos(phi), r * std::sin(phi), z};
    };
    int compared = 0, zero = 0;
    for (int n = 0; n < 100'000; ++n) {
        Configuration k;
        k.origin = {uniform(-2, 2), uniform(-2, 2), uniform(-2, 2)};
        k.frame = FrameAbout(direction());
        k.planeNormal = direction();
        k.planePoint = {uniform(-2, 2), uniform(-2, 2), uniform(-2, 2)};
        const std::array<Vec3d, 3> plane = FrameAbout(k.planeNormal);
        const Vec3d x = k.planePoint + uniform(-3, 3) * plane[0] + uniform(-3, 3) * plane[1];
        const Vec3d w = Normalize(x - k.origin);
        if (std::abs(Dot(w, k.frame[2])) < 0.05 || std::abs(Dot(w, k.planeNormal)) < 0.05
            || Length(x - k.origin) < 0.05) {
            continue;
        }
        const double expected = k.Expected(x), derived = k.Pdf(x);
        INFO("configuration " << n << ": derived " << derived << ", expected " << expected);
        if (expected == 0) {
            ++zero;
            REQUIRE(derived == 0);
        } else {
            ++compared;
            REQUIRE(std::abs(derived - expected) <= tolerance * expected);
        }
    }
    // Both sides of the hemisphere were seen often.
    CHECK(compared > 30'000);
    CHECK(zero > 30'000);
}
