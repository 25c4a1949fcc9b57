#include "raycast/embree_raycaster.h"

#include <embree3/rtcore.h>

#include <algorithm>
#include <cstring>
#include <utility>

namespace aether::rt {

namespace {

const char* ErrorName(RTCError code) {
    switch (code) {
    case RTC_ERROR_NONE:
        return "no error";
    case RTC_ERROR_UNKNOWN:
        return "unknown error";
    case RTC_ERROR_INVALID_ARGUMENT:
        return "invalid argument";
    case RTC_ERROR_INVALID_OPERATION:
        return "invalid operation";
    case RTC_ERROR_OUT_OF_MEMORY:
        return "out of memory";
    case RTC_ERROR_UNSUPPORTED_CPU:
        return "unsupported CPU";
    case RTC_ERROR_CANCELLED:
        return "cancelled";
    }
    return "unrecognized error";
}

RTCRay ToEmbree(const Ray& ray) {
    RTCRay r{};
    r.org_x = ray.o.x;
    r.org_y = ray.o.y;
    r.org_z = ray.o.z;
    r.dir_x = ray.d.x;
    r.dir_y = ray.d.y;
    r.dir_z = ray.d.z;
    r.tnear = ray.tMin;
    r.tfar = ray.tMax;
    r.mask = ~0u;
    r.flags = 0;
    r.time = 0;
    return r;
}

} // namespace

EmbreeRaycaster::EmbreeRaycaster() {
    device_ = rtcNewDevice(nullptr);
    if (!device_) {
        throw EmbreeError(std::string("cannot create an Embree device: ")
                          + ErrorName(rtcGetDeviceError(nullptr)));
    }
    scene_ = rtcNewScene(device_);
    ThrowIfError("cannot create an Embree scene");
}

EmbreeRaycaster::~EmbreeRaycaster() {
    if (scene_) {
        rtcReleaseScene(scene_);
    }
    if (device_) {
        rtcReleaseDevice(device_);
    }
}

EmbreeRaycaster::EmbreeRaycaster(EmbreeRaycaster&& other) noexcept
    : device_(std::exchange(other.device_, nullptr)), scene_(std::exchange(other.scene_, nullptr)),
      committed_(std::exchange(other.committed_, false)) {}

EmbreeRaycaster& EmbreeRaycaster::operator=(EmbreeRaycaster&& other) noexcept {
    EmbreeRaycaster old(std::move(*this));
    device_ = std::exchange(other.device_, nullptr);
    scene_ = std::exchange(other.scene_, nullptr);
    committed_ = std::exchange(other.committed_, false);
    return *this;
}

void EmbreeRaycaster::ThrowIfError(const char* what) const {
    if (RTCError code = rtcGetDeviceError(device_); code != RTC_ERROR_NONE) {
        throw EmbreeError(std::string(what) + ": " + ErrorName(code));
    }
}

uint32_t EmbreeRaycaster::AddTriangleMesh(std::span<const Vec3f> positions,
                                          std::span<const Triangle> triangles) {
    if (committed_) {
        throw EmbreeError("a mesh was added after the scene was committed");
    }
    for (const Triangle& t : triangles) {
        if (std::max({t.v0, t.v1, t.v2}) >= positions.size()) {
            throw EmbreeError("a triangle refers to a vertex index beyond the mesh's vertices");
        }
    }
    RTCGeometry geometry = rtcNewGeometry(device_, RTC_GEOMETRY_TYPE_TRIANGLE);
    // Embree allocates the buffers itself, padded for its 16-byte reads past the last vertex.
    auto* vertices = static_cast<float*>(
        rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                                3 * sizeof(float), positions.size()));
    auto* indices = static_cast<uint32_t*>(
        rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                3 * sizeof(uint32_t), triangles.size()));
    ThrowIfError("cannot allocate a triangle mesh");
    for (size_t i = 0; i < positions.size(); ++i) {
        vertices[3 * i + 0] = positions[i].x;
        vertices[3 * i + 1] = positions[i].y;
        vertices[3 * i + 2] = positions[i].z;
    }
    static_assert(sizeof(Triangle) == 3 * sizeof(uint32_t));
    std::memcpy(indices, triangles.data(), triangles.size_bytes());
    rtcCommitGeometry(geometry);
    uint32_t id = rtcAttachGeometry(scene_, geometry);
    rtcReleaseGeometry(geometry);
    ThrowIfError("cannot attach a triangle mesh");
    return id;
}

void EmbreeRaycaster::Commit() {
    rtcCommitScene(scene_);
    ThrowIfError("cannot build the scene's acceleration structure");
    committed_ = true;
}

std::optional<RayHit> EmbreeRaycaster::Intersect(const Ray& ray) const {
    if (!committed_) {
        throw EmbreeError("Intersect() called before Commit()");
    }
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    RTCRayHit rayHit{};
    rayHit.ray = ToEmbree(ray);
    rayHit.hit.geomID = RTC_INVALID_GEOMETRY_ID;
    rayHit.hit.primID = RTC_INVALID_GEOMETRY_ID;
    rtcIntersect1(scene_, &context, &rayHit);
    if (rayHit.hit.geomID == RTC_INVALID_GEOMETRY_ID) {
        return std::nullopt;
    }
    return RayHit{rayHit.ray.tfar,   rayHit.hit.u,
                  rayHit.hit.v,      rayHit.hit.geomID,
                  rayHit.hit.primID, {rayHit.hit.Ng_x, rayHit.hit.Ng_y, rayHit.hit.Ng_z}};
}

bool EmbreeRaycaster::Occluded(const Ray& ray) const {
    if (!committed_) {
        throw EmbreeError("Occluded() called before Commit()");
    }
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    RTCRay r = ToEmbree(ray);
    rtcOccluded1(scene_, &context, &r);
    // Embree marks an occluded ray by setting tfar to -inf.
    return r.tfar < 0.0f;
}

} // namespace aether::rt
