// Indexed triangle meshes: what every shape except the analytic sphere becomes.
#pragma once

#include "math/bounds.h"
#include "math/transform.h"
#include "math/vector.h"

#include <cstdint>
#include <vector>

namespace aether::rt {

struct Triangle {
    uint32_t v0, v1, v2;
};

struct TriangleMesh {
    std::vector<Vec3f> positions;
    std::vector<Vec3f> normals; // per vertex, or empty (then the geometric normal shades)
    std::vector<Vec2f> uvs;     // per vertex, or empty
    std::vector<Triangle> triangles;

    Bounds3f Bounds() const;
    // Positions and normals to world space (normals renormalized).
    void ApplyTransform(const Transform& toWorld);
    // Reverses every triangle's winding and every normal: the other side becomes the front.
    void FlipNormals();
};

} // namespace aether::rt
