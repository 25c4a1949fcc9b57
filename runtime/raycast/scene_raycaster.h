// A loaded scene's geometry in Embree: every shape's mesh (or analytic sphere), and ray queries
// that return the locally constant record generated code needs at a hit. Sampling code
// recomputes the hit point from the triangle's vertices (or the sphere) and the ray, which is
// where its geometry terms come from; the record itself does not depend on where in the
// triangle the ray landed, apart from the interpolated shading quantities.
#pragma once

#include "math/bounds.h"
#include "math/frame.h"
#include "math/vector.h"
#include "raycast/embree_raycaster.h"
#include "scene/scene_description.h"
#include "shapes/triangle_mesh.h"

#include <cstdint>
#include <optional>
#include <vector>

namespace aether::rt {

// What is at a surface point and the same over the locally flat patch around it: what
// densities and BSDFs read there. Path vertices are one, so that a ray cast writes its record
// where the vertex lives (a record built elsewhere and copied is read back as vectors before
// its narrow stores have landed, which stalls).
struct SurfaceRecord {
    Vec3f ng;               // unit geometric normal on the shape's front side
    Frame shading;          // around the interpolated vertex normal (ng without normals),
                            // its s axis along dp/du
    Vec2f uv;               // interpolated texture coordinates (barycentrics without them)
    int shape = -1;         // index into SceneDescription::shapes
    int material = -1;      // index into SceneDescription::bsdfs
    int emitter = -1;       // index into SceneDescription::emitters, -1 when not emissive
    uint32_t primitive = 0; // triangle index within the shape's mesh
};

// A record with the geometry it was found on.
struct SurfaceHit : SurfaceRecord {
    enum class Kind : uint8_t { Triangle, Sphere };
    Kind kind = Kind::Triangle;
    float t = 0;
    Vec3f p0, p1, p2;     // world-space triangle vertices (triangles)
    Vec3f center;         // sphere
    float radius = 0;     // sphere
    float b1 = 0, b2 = 0; // barycentrics of the hit for vertices 1 and 2 (triangles)
};

class SceneRaycaster {
public:
    // Reads every shape's mesh and builds the acceleration structure; throws SceneError for a
    // bad mesh file or a sphere under a transform that does not keep it a sphere.
    explicit SceneRaycaster(const SceneDescription& scene, Traversal traversal = Traversal::Robust);

    // Safe to call from many threads at once; neither query allocates.
    // The nearest hit with its geometry, none for a miss.
    std::optional<SurfaceHit> Intersect(const Ray& ray) const;
    // The same for hot paths, which keep the record where they use it (see SurfaceRecord):
    // the nearest hit's record written into *record and its point into *p (on a triangle the
    // corners' combination by the barycentrics, closer to the surface than o + t d; on a
    // sphere o + t d); false, with neither written, for a miss.
    bool Intersect(const Ray& ray, SurfaceRecord* record, Vec3f* p) const;
    bool Occluded(const Ray& ray) const;

    // The record of a point that was not found by a ray (a sampled point on an emitter): on
    // triangle `primitive` of a mesh shape at barycentrics (b1, b2), or on a sphere shape where
    // its outward unit normal is n. t is 0.
    SurfaceHit TriangleSurface(int shape, uint32_t primitive, float b1, float b2) const;
    SurfaceHit SphereSurface(int shape, Vec3f n) const;
    // TriangleSurface's record written into *record; returns the point (the corners'
    // combination by the barycentrics).
    Vec3f TriangleSurface(int shape, uint32_t primitive, float b1, float b2,
                          SurfaceRecord* record) const;
    // The world-space sphere of a sphere shape, none for a mesh.
    std::optional<Sphere> SphereShape(int shape) const;

    size_t TriangleCount() const { return triangleCount_; }
    size_t SphereCount() const { return sphereCount_; }
    const Bounds3f& Bounds() const { return bounds_; }
    // The world-space mesh of a shape (empty for spheres).
    const TriangleMesh& Mesh(int shape) const;

private:
    struct Geometry {
        int shape = -1;
        int material = -1;
        int emitter = -1;
        bool flipNormals = false; // spheres: the inside is the front
        int mesh = -1;            // index into meshes_, -1 for a sphere
        Sphere sphere;
    };

    // The record at a point of g, written into `out`: on triangle `primitive` at barycentrics
    // (b1, b2), or on the sphere where its outward unit normal is sphereNormal.
    void Record(const Geometry& g, uint32_t primitive, float b1, float b2, Vec3f sphereNormal,
                SurfaceRecord& out) const;
    // The record with its geometry.
    SurfaceHit Hit(const Geometry& g, uint32_t primitive, float b1, float b2,
                   Vec3f sphereNormal) const;
    // The point of triangle `primitive` of g's mesh at barycentrics (b1, b2).
    Vec3f TrianglePoint(const Geometry& g, uint32_t primitive, float b1, float b2) const;

    EmbreeRaycaster raycaster_;
    std::vector<TriangleMesh> meshes_;
    // Per flat mesh (no vertex normals, or equal ones at each triangle's corners), each
    // triangle's shading frame and unit geometric normal, computed once (48 bytes a triangle):
    // the hit record then normalizes nothing. Empty for other meshes.
    struct FlatTriangle {
        Frame shading;
        Vec3f ng;
    };
    static std::vector<FlatTriangle> FlatFrames(const TriangleMesh& mesh);
    std::vector<std::vector<FlatTriangle>> flatFrames_;
    std::vector<int> shapeMesh_;          // per shape: index into meshes_ or -1
    std::vector<uint32_t> shapeGeometry_; // per shape: its Embree geometry id
    std::vector<Geometry> geometries_;    // indexed by Embree geometry id
    size_t triangleCount_ = 0, sphereCount_ = 0;
    Bounds3f bounds_;
};

} // namespace aether::rt
