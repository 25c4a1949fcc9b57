// Shadow rays between surface points that do not hit the surfaces they start and end on
// (pbrt-v4's OffsetRayOrigin and SpawnRayTo). A hit point is only known up to the rounding of
// how it was computed; the origin moves along the geometric normal, to the side the ray
// leaves through, by that error's extent, and is then rounded away from the surface, so the
// surface lies behind the ray whatever the rounding. Nothing here allocates.
#pragma once

#include "math/vector.h"
#include "raycast/embree_raycaster.h"
#include "raycast/scene_raycaster.h"

namespace aether::rt {

// A per-component bound on the rounding error of a point computed on a surface, 2^-17 times
// its largest coordinate magnitude in every component. Points computed as o + t d from
// Embree's hit distance can stray from the surface by more than 2^-19 of that magnitude
// (visibility_test fails with 2^-19 and passes with 2^-18), so 2^-17 leaves a factor of two;
// pbrt-v4 tracks the bound exactly per shape, Mitsuba 3 uses 1500 ulps of (1 + max |p|).
Vec3f PointError(Vec3f p);

// p moved off its surface (geometric normal n, any length) towards the side w points to.
// n = 0 (a point light, a pinhole) leaves p in place.
Vec3f OffsetRayOrigin(Vec3f p, Vec3f pError, Vec3f n, Vec3f w);

// The segment from pFrom to pTo, both offset off their surfaces, as a ray with d = pTo' −
// pFrom' and tMax just short of 1 (pbrt-v4's ShadowEpsilon), so neither end is hit.
Ray SpawnRayTo(Vec3f pFrom, Vec3f nFrom, Vec3f pTo, Vec3f nTo);

// Whether nothing lies between the two points (geometric normals; 0 for points in space).
bool Unoccluded(const SceneRaycaster& scene, Vec3f pFrom, Vec3f nFrom, Vec3f pTo, Vec3f nTo);

} // namespace aether::rt
