// Ray casting against triangle meshes with Embree 3 (single rays; packets come with schedules).
#pragma once

#include "math/vector.h"

#include <cstdint>
#include <limits>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>

// Embree's handles are opaque pointers; spelling them here keeps <embree3/rtcore.h> out of users.
struct RTCDeviceTy;
struct RTCSceneTy;

namespace aether::rt {

struct Ray {
    Vec3f o;
    Vec3f d;
    float tMin = 0.0f;
    float tMax = std::numeric_limits<float>::infinity();
};

struct RayHit {
    float t = 0;
    // Barycentric coordinates of the hit with respect to vertices 1 and 2 of the triangle.
    float b1 = 0, b2 = 0;
    uint32_t geometryId = 0;
    uint32_t primitiveId = 0;
    Vec3f ng; // unnormalized geometric normal, (v1 - v0) x (v2 - v0)
};

struct Triangle {
    uint32_t v0, v1, v2;
};

// Thrown when Embree reports an error (device creation, invalid geometry, ...).
class EmbreeError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

class EmbreeRaycaster {
public:
    EmbreeRaycaster();
    ~EmbreeRaycaster();
    EmbreeRaycaster(const EmbreeRaycaster&) = delete;
    EmbreeRaycaster& operator=(const EmbreeRaycaster&) = delete;
    EmbreeRaycaster(EmbreeRaycaster&& other) noexcept;
    EmbreeRaycaster& operator=(EmbreeRaycaster&& other) noexcept;

    // Adds a mesh whose vertex indices refer to `positions`; returns its geometry id.
    // Must be called before Commit().
    uint32_t AddTriangleMesh(std::span<const Vec3f> positions, std::span<const Triangle> triangles);

    // Builds the acceleration structure; queries are valid only after it.
    void Commit();

    std::optional<RayHit> Intersect(const Ray& ray) const;
    bool Occluded(const Ray& ray) const;

private:
    void ThrowIfError(const char* what) const;

    RTCDeviceTy* device_ = nullptr;
    RTCSceneTy* scene_ = nullptr;
    bool committed_ = false;
};

} // namespace aether::rt
