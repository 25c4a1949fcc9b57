// A path vertex: where it lies and the locally constant record of what is there (the surface's
// frame, material, emitter), enough to evaluate every strategy's density and the integrand
// there. Path keeps vertices in uninitialized storage and every strategy sets all of their
// members; a ray cast writes the record in place (SceneRaycaster::Intersect).
#pragma once

#include "math/vector.h"
#include "raycast/scene_raycaster.h"

#include <cstdint>

namespace aether::rt {

// The record's ng is the camera's forward direction for a sensor vertex and 0 for an
// environment one; a sensor vertex's uv is its uniform lens sample.
struct Vertex : SurfaceRecord {
    enum class Kind : uint8_t {
        Sensor,      // a point on the camera's lens (the pinhole itself for a pinhole)
        Surface,     // a point on a shape
        Environment, // a direction at infinity, where environment emitters shine from
    };
    Kind kind;
    // The position; for an environment vertex the unit direction towards it.
    Vec3f p;
};

} // namespace aether::rt
