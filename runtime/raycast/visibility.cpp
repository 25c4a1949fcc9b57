#include "raycast/visibility.h"

#include <cmath>
#include <limits>

namespace aether::rt {

namespace {

constexpr float kRelativeError = 0x1p-17f;
constexpr float kShadowEpsilon = 1e-4f;

float RoundAway(float value, float direction) {
    if (direction > 0) {
        return std::nextafter(value, std::numeric_limits<float>::infinity());
    }
    if (direction < 0) {
        return std::nextafter(value, -std::numeric_limits<float>::infinity());
    }
    return value;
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
