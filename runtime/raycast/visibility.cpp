#include "raycast/visibility.h"

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>

namespace aether::rt {

namespace {

constexpr float kRelativeError = 0x1p-17f;
constexpr float kShadowEpsilon = 1e-4f;

// One ulp further from 0 in the direction's sign (pbrt-v4's NextFloatUp/Down, on the bits:
// std::nextafter is an out-of-line call, and this runs for every ray origin).
float RoundAway(float value, float direction) {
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

} // namespace

Vec3f PointError(Vec3f p) {
    const float e = kRelativeError * MaxComponent(Abs(p));
    return {e, e, e};
}

Vec3f OffsetRayOrigin(Vec3f p, Vec3f pError, Vec3f n, Vec3f w) {
    const float length = Length(n);
    if (!(length > 0)) {
        return p;
    }
    const Vec3f nUnit = n * (1 / length);
    const float d = Dot(Abs(nUnit), pError);
    // A direction in the tangent plane (w · n = 0) leaves on the front, as in pbrt-v4: both
    // ends of a connection along a plane then sit on the same side of it.
    const Vec3f offset = nUnit * (Dot(w, nUnit) < 0 ? -d : d);
    Vec3f po = p + offset;
    // Rounding the sum could land back on the surface; step one ulp further outwards.
    po.x = RoundAway(po.x, offset.x);
    po.y = RoundAway(po.y, offset.y);
    po.z = RoundAway(po.z, offset.z);
    return po;
}

Ray SpawnRayTo(Vec3f pFrom, Vec3f nFrom, Vec3f pTo, Vec3f nTo) {
    const Vec3f from = OffsetRayOrigin(pFrom, PointError(pFrom), nFrom, pTo - pFrom);
    const Vec3f to = OffsetRayOrigin(pTo, PointError(pTo), nTo, from - pTo);
    return {from, to - from, 0.0f, 1 - kShadowEpsilon};
}

bool Unoccluded(const SceneRaycaster& scene, Vec3f pFrom, Vec3f nFrom, Vec3f pTo, Vec3f nTo) {
    return !scene.Occluded(SpawnRayTo(pFrom, nFrom, pTo, nTo));
}

} // namespace aether::rt
