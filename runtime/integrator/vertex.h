// A path vertex: where it lies and the locally constant record of what is there (the surface's
// frame, material, emitter), enough to evaluate every strategy's density and the integrand
// there. Its members have no initializers of their own here; Path keeps vertices in
// uninitialized storage and every strategy sets all of them.
#pragma once

#include "math/frame.h"
#include "math/vector.h"

#include <cstdint>

namespace aether::rt {

struct Vertex {
    enum class Kind : uint8_t {
        Sensor,      // a point on the camera's lens (the pinhole itself for a pinhole)
        Surface,     // a point on a shape
        Environment, // a direction at infinity, where environment emitters shine from
    };
    Kind kind;
    // The position; for an environment vertex the unit direction towards it.
    Vec3f p;
    // The unit geometric normal on the shape's front side; 0 for sensors and environments.
    Vec3f ng;
    Frame shading;
    // Texture coordinates on a surface; for a sensor vertex the uniform lens sample.
    Vec2f uv;
    int material, emitter, shape;
    uint32_t primitive;
};

} // namespace aether::rt
