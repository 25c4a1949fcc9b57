#include "raycast/visibility.h"

namespace aether::rt {

namespace {

// pbrt-v4's ShadowEpsilon.
constexpr float kShadowEpsilon = 1e-4f;

} // namespace

Ray SpawnRayTo(Vec3f pFrom, Vec3f nFrom, Vec3f pTo, Vec3f nTo) {
    const Vec3f from = OffsetRayOrigin(pFrom, PointError(pFrom), nFrom, pTo - pFrom);
    const Vec3f to = OffsetRayOrigin(pTo, PointError(pTo), nTo, from - pTo);
    return {from, to - from, 0.0f, 1 - kShadowEpsilon};
}

bool Unoccluded(const SceneRaycaster& scene, Vec3f pFrom, Vec3f nFrom, Vec3f pTo, Vec3f nTo) {
    return !scene.Occluded(SpawnRayTo(pFrom, nFrom, pTo, nTo));
}

} // namespace aether::rt
