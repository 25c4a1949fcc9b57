#include "shapes/triangle_mesh.h"

#include <utility>

namespace aether::rt {

Bounds3f TriangleMesh::Bounds() const {
    Bounds3f b;
    for (Vec3f p : positions) {
        b.Extend(p);
    }
    return b;
}

void TriangleMesh::ApplyTransform(const Transform& toWorld) {
    if (toWorld.IsIdentity()) {
        return;
    }
    for (Vec3f& p : positions) {
        p = toWorld.ApplyPoint(p);
    }
    for (Vec3f& n : normals) {
        const Vec3f t = toWorld.ApplyNormal(n);
        n = LengthSquared(t) > 0 ? Normalize(t) : t;
    }
}

void TriangleMesh::FlipNormals() {
    for (Triangle& t : triangles) {
        std::swap(t.v1, t.v2);
    }
    for (Vec3f& n : normals) {
        n = -n;
    }
}

} // namespace aether::rt
