// Shadow rays between surface points that do not hit the surfaces they start and end on
// (pbrt-v4's OffsetRayOrigin and SpawnRayTo). A hit point is only known up to the rounding of
// how it was computed; the origin moves along the geometric normal, to the side the ray
// leaves through, by that error's extent, and is then rounded away from the surface, so the
// surface lies behind the ray whatever the rounding. Nothing here allocates.
#pragma once

#include "math/vector.h"
#include "raycast/embree_raycaster.h"
#include "raycast/scene_raycaster.h"

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>

namespace aether::rt {

// A per-component bound on the rounding error of a point computed on a surface, 2^-17 times
// its largest coordinate magnitude in every component. Points computed as o + t d from
// Embree's hit distance can stray from the surface by more than 2^-19 of that magnitude
// (visibility_test fails with 2^-19 and passes with 2^-18), so 2^-17 leaves a factor of two;
// pbrt-v4 tracks the bound exactly per shape, Mitsuba 3 uses 1500 ulps of (1 + max |p|).
inline Vec3f PointError(Vec3f p) {
    const float e = 0x1p-17f * MaxComponent(Abs(p));
    return {e, e, e};
}

// p moved off its surface (geometric normal n, any length) towards the side w points to.
// n = 0 (a point light, a pinhole) leaves p in place.
namespace detail {
// One ulp further from 0 in the direction's sign (pbrt-v4's NextFloatUp/Down, on the bits).
inline float RoundAway(float value, float direction) {
    if (direction == 0 || !std::isfinite(value)) {
        return value;
    }
    if (value == 0) {
        return direction > 0 ? std::numeric_limits<float>::denorm_min()
                             : -std::numeric_limits<float>::denorm_min();
    }
    // Moving away from zero adds one to the magnitude's bits; towards zero subtracts one.
    const uint32_t bits = std::bit_cast<uint32_t>(value);
    return std::bit_cast<float>((value > 0) == (direction > 0) ? bits + 1 : bits - 1);
}
} // namespace detail

inline Vec3f OffsetRayOrigin(Vec3f p, Vec3f pError, Vec3f n, Vec3f w) {
    const float length2 = LengthSquared(n);
    if (!(length2 > 0)) {
        return p;
    }
    // The unit normal times the error's extent along it, (n / |n|) (|n| / |n| · pError), is
    // n (|n| · pError) / |n|²: one division, no square root (this runs for every ray).
    const float d = Dot(Abs(n), pError) / length2;
    // A direction in the tangent plane (w · n = 0) leaves on the front, as in pbrt-v4: both
    // ends of a connection along a plane then sit on the same side of it.
    const Vec3f offset = n * (Dot(w, n) < 0 ? -d : d);
    Vec3f po = p + offset;
    // Rounding the sum could land back on the surface; step one ulp further outwards.
    po.x = detail::RoundAway(po.x, offset.x);
    po.y = detail::RoundAway(po.y, offset.y);
    po.z = detail::RoundAway(po.z, offset.z);
    return po;
}

// The segment from pFrom to pTo, both offset off their surfaces, as a ray with d = pTo' −
// pFrom' and tMax just short of 1 (pbrt-v4's ShadowEpsilon), so neither end is hit.
Ray SpawnRayTo(Vec3f pFrom, Vec3f nFrom, Vec3f pTo, Vec3f nTo);

// Whether nothing lies between the two points (geometric normals; 0 for points in space).
bool Unoccluded(const SceneRaycaster& scene, Vec3f pFrom, Vec3f nFrom, Vec3f pTo, Vec3f nTo);

} // namespace aether::rt
