#include "raycast/scene_raycaster.h"

#include "shapes/shape_mesh.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

namespace aether::rt {

namespace {

// A sphere under to_world: the transform must be a rotation and uniform scale plus a
// translation (what keeps a sphere a sphere).
Sphere TransformSphere(const ShapeDesc& shape) {
    const Transform& t = shape.toWorld;
    const Vec3f ex = t.ApplyVector({1, 0, 0}), ey = t.ApplyVector({0, 1, 0}),
                ez = t.ApplyVector({0, 0, 1});
    const float sx = Length(ex), sy = Length(ey), sz = Length(ez);
    const float tolerance = 1e-4f * std::max({sx, sy, sz});
    if (std::abs(sx - sy) > tolerance || std::abs(sx - sz) > tolerance
        || std::abs(Dot(ex, ey)) > tolerance * sx || std::abs(Dot(ex, ez)) > tolerance * sx
        || std::abs(Dot(ey, ez)) > tolerance * sx) {
        throw SceneError(shape.where, "a sphere's to_world may only translate, rotate and scale "
                                      "uniformly");
    }
    return {t.ApplyPoint(shape.center), shape.radius * sx};
}

// A shading frame around n whose first axis follows `dpdu` (made orthogonal to n), so that
// anisotropic BSDFs (alpha_u, alpha_v) align with the surface parameterization as in Mitsuba;
// an arbitrary frame where dpdu is degenerate or parallel to n.
Frame FrameAlong(Vec3f n, Vec3f dpdu) {
    const Vec3f tangent = dpdu - n * Dot(n, dpdu);
    if (!(LengthSquared(tangent) > 1e-12f * LengthSquared(dpdu))) {
        return Frame::FromZ(n);
    }
    const Vec3f s = Normalize(tangent);
    return {s, Cross(n, s), n};
}

// dp/du of a triangle under its uv parameterization (pbrt's formula); zero when degenerate.
Vec3f TriangleDpdu(Vec3f p0, Vec3f p1, Vec3f p2, Vec2f uv0, Vec2f uv1, Vec2f uv2) {
    const Vec2f duv02 = uv0 - uv2, duv12 = uv1 - uv2;
    const float det = duv02.x * duv12.y - duv02.y * duv12.x;
    if (std::abs(det) < 1e-12f) {
        return {};
    }
    return ((p0 - p2) * duv12.y - (p1 - p2) * duv02.y) / det;
}

// The texture coordinates at a triangle's corners; without any, the barycentrics parameterize
// the triangle, as in Mitsuba.
inline std::array<Vec2f, 3> CornerUvs(const TriangleMesh& mesh, const Triangle& tri) {
    if (mesh.uvs.empty()) {
        return {Vec2f{0, 0}, Vec2f{1, 0}, Vec2f{0, 1}};
    }
    return {mesh.uvs[tri.v0], mesh.uvs[tri.v1], mesh.uvs[tri.v2]};
}

} // namespace

// The shading frame of every triangle of a flat mesh, one whose shading normal is constant
// over each triangle (no vertex normals, or the same normal at a triangle's three vertices,
// as on rectangles and cubes): its normal (and the geometric normal), its first axis along dp/du.
// Empty for other meshes.
std::vector<SceneRaycaster::FlatTriangle> SceneRaycaster::FlatFrames(const TriangleMesh& mesh) {
    std::vector<FlatTriangle> frames;
    frames.reserve(mesh.triangles.size());
    for (const Triangle& tri : mesh.triangles) {
        const Vec3f p0 = mesh.positions[tri.v0], p1 = mesh.positions[tri.v1],
                    p2 = mesh.positions[tri.v2];
        const Vec3f ng = Normalize(Cross(p1 - p0, p2 - p0));
        Vec3f ns = ng;
        if (!mesh.normals.empty()) {
            const Vec3f n = mesh.normals[tri.v0];
            if (!(n == mesh.normals[tri.v1] && n == mesh.normals[tri.v2])) {
                return {};
            }
            if (LengthSquared(n) > 0) {
                ns = Normalize(n);
            }
        }
        const auto [uv0, uv1, uv2] = CornerUvs(mesh, tri);
        frames.push_back({FrameAlong(ns, TriangleDpdu(p0, p1, p2, uv0, uv1, uv2)), ng});
    }
    return frames;
}

SceneRaycaster::SceneRaycaster(const SceneDescription& scene, Traversal traversal)
    : raycaster_(traversal) {
    shapeMesh_.assign(scene.shapes.size(), -1);
    shapeGeometry_.assign(scene.shapes.size(), 0);
    for (size_t i = 0; i < scene.shapes.size(); ++i) {
        const ShapeDesc& shape = scene.shapes[i];
        Geometry g;
        g.shape = static_cast<int>(i);
        g.material = shape.bsdf;
        g.emitter = shape.emitter;
        uint32_t id = 0;
        if (shape.type == ShapeDesc::Type::Sphere) {
            g.sphere = TransformSphere(shape);
            g.flipNormals = shape.flipNormals;
            id = raycaster_.AddSpheres({&g.sphere, 1});
            bounds_.Extend(g.sphere.center
                           - Vec3f(g.sphere.radius, g.sphere.radius, g.sphere.radius));
            bounds_.Extend(g.sphere.center
                           + Vec3f(g.sphere.radius, g.sphere.radius, g.sphere.radius));
            ++sphereCount_;
        } else {
            TriangleMesh mesh = BuildShapeMesh(shape);
            id = raycaster_.AddTriangleMesh(mesh.positions, mesh.triangles);
            bounds_.Extend(mesh.Bounds());
            triangleCount_ += mesh.triangles.size();
            g.mesh = static_cast<int>(meshes_.size());
            shapeMesh_[i] = g.mesh;
            flatFrames_.push_back(FlatFrames(mesh));
            meshes_.push_back(std::move(mesh));
        }
        if (id >= geometries_.size()) {
            geometries_.resize(id + 1);
        }
        geometries_[id] = g;
        shapeGeometry_[i] = id;
    }
    raycaster_.Commit();
}

const TriangleMesh& SceneRaycaster::Mesh(int shape) const {
    static const TriangleMesh kEmpty;
    const int mesh = shapeMesh_.at(static_cast<size_t>(shape));
    return mesh < 0 ? kEmpty : meshes_[static_cast<size_t>(mesh)];
}

bool SceneRaycaster::Occluded(const Ray& ray) const {
    return raycaster_.Occluded(ray);
}

std::optional<SurfaceHit> SceneRaycaster::Intersect(const Ray& ray) const {
    RayHit h;
    if (!raycaster_.Intersect(ray, &h)) {
        return std::nullopt;
    }
    // Only a sphere's record reads the normal Embree reports (a triangle's comes with its mesh).
    const Geometry& g = geometries_[h.geometryId];
    SurfaceHit hit = Hit(g, h.primitiveId, h.b1, h.b2, g.mesh < 0 ? Normalize(h.ng) : Vec3f{});
    hit.t = h.t;
    return hit;
}

bool SceneRaycaster::Intersect(const Ray& ray, SurfaceRecord* record, Vec3f* p) const {
    RayHit h;
    if (!raycaster_.Intersect(ray, &h)) {
        return false;
    }
    const Geometry& g = geometries_[h.geometryId];
    if (g.mesh < 0) {
        Record(g, h.primitiveId, 0, 0, Normalize(h.ng), *record);
        *p = ray.o + ray.d * h.t;
    } else {
        Record(g, h.primitiveId, h.b1, h.b2, {}, *record);
        *p = TrianglePoint(g, h.primitiveId, h.b1, h.b2);
    }
    return true;
}

SurfaceHit SceneRaycaster::TriangleSurface(int shape, uint32_t primitive, float b1,
                                           float b2) const {
    return Hit(geometries_[shapeGeometry_.at(static_cast<size_t>(shape))], primitive, b1, b2, {});
}

Vec3f SceneRaycaster::TriangleSurface(int shape, uint32_t primitive, float b1, float b2,
                                      SurfaceRecord* record) const {
    const Geometry& g = geometries_[shapeGeometry_.at(static_cast<size_t>(shape))];
    Record(g, primitive, b1, b2, {}, *record);
    return TrianglePoint(g, primitive, b1, b2);
}

SurfaceHit SceneRaycaster::SphereSurface(int shape, Vec3f n) const {
    return Hit(geometries_[shapeGeometry_.at(static_cast<size_t>(shape))], 0, 0, 0, n);
}

std::optional<Sphere> SceneRaycaster::SphereShape(int shape) const {
    const Geometry& g = geometries_[shapeGeometry_.at(static_cast<size_t>(shape))];
    return g.mesh < 0 ? std::optional<Sphere>(g.sphere) : std::nullopt;
}

SurfaceHit SceneRaycaster::Hit(const Geometry& g, uint32_t primitive, float b1, float b2,
                               Vec3f sphereNormal) const {
    SurfaceHit hit;
    Record(g, primitive, b1, b2, sphereNormal, hit);
    if (g.mesh < 0) {
        hit.kind = SurfaceHit::Kind::Sphere;
        hit.center = g.sphere.center;
        hit.radius = g.sphere.radius;
        return hit;
    }
    const TriangleMesh& mesh = meshes_[static_cast<size_t>(g.mesh)];
    const Triangle& tri = mesh.triangles[primitive];
    hit.p0 = mesh.positions[tri.v0];
    hit.p1 = mesh.positions[tri.v1];
    hit.p2 = mesh.positions[tri.v2];
    hit.b1 = b1;
    hit.b2 = b2;
    return hit;
}

Vec3f SceneRaycaster::TrianglePoint(const Geometry& g, uint32_t primitive, float b1,
                                    float b2) const {
    const TriangleMesh& mesh = meshes_[static_cast<size_t>(g.mesh)];
    const Triangle& tri = mesh.triangles[primitive];
    return mesh.positions[tri.v0] * (1 - b1 - b2) + mesh.positions[tri.v1] * b1
           + mesh.positions[tri.v2] * b2;
}

void SceneRaycaster::Record(const Geometry& g, uint32_t primitive, float b1, float b2,
                            Vec3f sphereNormal, SurfaceRecord& out) const {
    // Every member is given in one aggregate, written where the caller keeps it (see
    // SurfaceRecord): a default-constructed record would be cleared first.
    if (g.mesh < 0) {
        const Vec3f n = sphereNormal;
        const Vec3f ng = g.flipNormals ? -n : n;
        // Mitsuba's sphere parameterization: u the azimuth / 2 pi, v the polar angle / pi.
        const float phi = std::atan2(n.y, n.x);
        const Vec2f uv{(phi < 0 ? phi + 2 * std::numbers::pi_v<float> : phi)
                           / (2 * std::numbers::pi_v<float>),
                       std::acos(std::clamp(n.z, -1.0f, 1.0f)) / std::numbers::pi_v<float>};
        // dp/du runs along the azimuth.
        out = {ng, FrameAlong(ng, {-n.y, n.x, 0}), uv, g.shape, g.material, g.emitter, primitive};
        return;
    }
    const TriangleMesh& mesh = meshes_[static_cast<size_t>(g.mesh)];
    const Triangle& tri = mesh.triangles[primitive];
    const float b0 = 1 - b1 - b2;
    const auto [uv0, uv1, uv2] = CornerUvs(mesh, tri);
    const Vec2f uv = uv0 * b0 + uv1 * b1 + uv2 * b2;
    const std::vector<FlatTriangle>& flat = flatFrames_[static_cast<size_t>(g.mesh)];
    if (!flat.empty()) {
        const FlatTriangle& f = flat[primitive];
        out = {f.ng, f.shading, uv, g.shape, g.material, g.emitter, primitive};
        return;
    }
    const Vec3f p0 = mesh.positions[tri.v0], p1 = mesh.positions[tri.v1],
                p2 = mesh.positions[tri.v2];
    const Vec3f ng = Normalize(Cross(p1 - p0, p2 - p0));
    Vec3f ns = ng;
    if (!mesh.normals.empty()) {
        const Vec3f n =
            mesh.normals[tri.v0] * b0 + mesh.normals[tri.v1] * b1 + mesh.normals[tri.v2] * b2;
        if (LengthSquared(n) > 0) {
            ns = Normalize(n);
        }
    }
    out = {ng,         FrameAlong(ns, TriangleDpdu(p0, p1, p2, uv0, uv1, uv2)),
           uv,         g.shape,
           g.material, g.emitter,
           primitive};
}

} // namespace aether::rt
