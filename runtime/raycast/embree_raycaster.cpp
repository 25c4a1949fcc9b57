#include "raycast/embree_raycaster.h"

#include <embree3/rtcore.h>

#include <algorithm>
#include <cmath>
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

// Fills Embree's ray in place: built as a local and copied, its narrowly written members are
// read back as vectors, which stalls on every ray.
void ToEmbree(const Ray& ray, RTCRay& r) {
    r.org_x = ray.o.x;
    r.org_y = ray.o.y;
    r.org_z = ray.o.z;
    r.tnear = ray.tMin;
    r.dir_x = ray.d.x;
    r.dir_y = ray.d.y;
    r.dir_z = ray.d.z;
    r.time = 0;
    r.tfar = ray.tMax;
    r.mask = ~0u;
    r.id = 0;
    r.flags = 0;
}

// The nearest root of |o + t d - c|^2 = r^2 in (tMin, tMax), in double precision: float loses
// the small root when the ray starts far from a small sphere.
std::optional<float> IntersectSphere(const Sphere& s, Vec3f o, Vec3f d, float tMin, float tMax) {
    const double ox = double(o.x) - s.center.x, oy = double(o.y) - s.center.y,
                 oz = double(o.z) - s.center.z;
    const double a = double(d.x) * d.x + double(d.y) * d.y + double(d.z) * d.z;
    const double b = 2 * (ox * d.x + oy * d.y + oz * d.z);
    const double c = ox * ox + oy * oy + oz * oz - double(s.radius) * s.radius;
    const double discriminant = b * b - 4 * a * c;
    if (discriminant < 0 || a == 0) {
        return std::nullopt;
    }
    // Numerically stable roots (no cancellation between -b and the square root).
    const double q = -0.5 * (b + std::copysign(std::sqrt(discriminant), b));
    double t0 = q / a, t1 = q != 0 ? c / q : t0;
    if (t0 > t1) {
        std::swap(t0, t1);
    }
    for (double t : {t0, t1}) {
        if (t > tMin && t < tMax) {
            return static_cast<float>(t);
        }
    }
    return std::nullopt;
}

void SphereBounds(const RTCBoundsFunctionArguments* args) {
    const auto* spheres = static_cast<const Sphere*>(args->geometryUserPtr);
    const Sphere& s = spheres[args->primID];
    *args->bounds_o = {s.center.x - s.radius, s.center.y - s.radius, s.center.z - s.radius, 0,
                       s.center.x + s.radius, s.center.y + s.radius, s.center.z + s.radius, 0};
}

// Only single rays reach these callbacks (the raycaster issues rtcIntersect1/rtcOccluded1).
void SphereIntersect(const RTCIntersectFunctionNArguments* args) {
    if (args->N != 1 || args->valid[0] == 0) {
        return;
    }
    const auto* spheres = static_cast<const Sphere*>(args->geometryUserPtr);
    const Sphere& s = spheres[args->primID];
    auto* rayHit = reinterpret_cast<RTCRayHit*>(args->rayhit);
    RTCRay& ray = rayHit->ray;
    const Vec3f o{ray.org_x, ray.org_y, ray.org_z}, d{ray.dir_x, ray.dir_y, ray.dir_z};
    const std::optional<float> t = IntersectSphere(s, o, d, ray.tnear, ray.tfar);
    if (!t) {
        return;
    }
    const Vec3f n = o + d * *t - s.center;
    ray.tfar = *t;
    rayHit->hit.u = 0;
    rayHit->hit.v = 0;
    rayHit->hit.Ng_x = n.x;
    rayHit->hit.Ng_y = n.y;
    rayHit->hit.Ng_z = n.z;
    rayHit->hit.primID = args->primID;
    rayHit->hit.geomID = args->geomID;
    rayHit->hit.instID[0] = args->context->instID[0];
}

void SphereOccluded(const RTCOccludedFunctionNArguments* args) {
    if (args->N != 1 || args->valid[0] == 0) {
        return;
    }
    const auto* spheres = static_cast<const Sphere*>(args->geometryUserPtr);
    auto* ray = reinterpret_cast<RTCRay*>(args->ray);
    const Vec3f o{ray->org_x, ray->org_y, ray->org_z}, d{ray->dir_x, ray->dir_y, ray->dir_z};
    if (IntersectSphere(spheres[args->primID], o, d, ray->tnear, ray->tfar)) {
        ray->tfar = -std::numeric_limits<float>::infinity();
    }
}

} // namespace

EmbreeRaycaster::EmbreeRaycaster(Traversal traversal) {
    device_ = rtcNewDevice(nullptr);
    if (!device_) {
        throw EmbreeError(std::string("cannot create an Embree device: ")
                          + ErrorName(rtcGetDeviceError(nullptr)));
    }
    scene_ = rtcNewScene(device_);
    rtcSetSceneFlags(scene_,
                     traversal == Traversal::Robust ? RTC_SCENE_FLAG_ROBUST : RTC_SCENE_FLAG_NONE);
    // Scenes are built once and traced millions of times: the slower, better build (spatial
    // splits) pays for itself, as in Mitsuba.
    rtcSetSceneBuildQuality(scene_, RTC_BUILD_QUALITY_HIGH);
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
      committed_(std::exchange(other.committed_, false)), spheres_(std::move(other.spheres_)) {}

EmbreeRaycaster& EmbreeRaycaster::operator=(EmbreeRaycaster&& other) noexcept {
    EmbreeRaycaster old(std::move(*this));
    device_ = std::exchange(other.device_, nullptr);
    scene_ = std::exchange(other.scene_, nullptr);
    committed_ = std::exchange(other.committed_, false);
    spheres_ = std::move(other.spheres_);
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

uint32_t EmbreeRaycaster::AddSpheres(std::span<const Sphere> spheres) {
    if (committed_) {
        throw EmbreeError("spheres were added after the scene was committed");
    }
    for (const Sphere& s : spheres) {
        if (!(s.radius > 0)) {
            throw EmbreeError("a sphere's radius must be positive");
        }
    }
    spheres_.push_back(std::make_unique<std::vector<Sphere>>(spheres.begin(), spheres.end()));
    RTCGeometry geometry = rtcNewGeometry(device_, RTC_GEOMETRY_TYPE_USER);
    rtcSetGeometryUserPrimitiveCount(geometry, static_cast<unsigned>(spheres.size()));
    rtcSetGeometryUserData(geometry, spheres_.back()->data());
    rtcSetGeometryBoundsFunction(geometry, SphereBounds, nullptr);
    rtcSetGeometryIntersectFunction(geometry, SphereIntersect);
    rtcSetGeometryOccludedFunction(geometry, SphereOccluded);
    rtcCommitGeometry(geometry);
    uint32_t id = rtcAttachGeometry(scene_, geometry);
    rtcReleaseGeometry(geometry);
    ThrowIfError("cannot attach spheres");
    return id;
}

void EmbreeRaycaster::Commit() {
    rtcCommitScene(scene_);
    ThrowIfError("cannot build the scene's acceleration structure");
    committed_ = true;
}

bool EmbreeRaycaster::Intersect(const Ray& ray, RayHit* hit) const {
    if (!committed_) {
        throw EmbreeError("Intersect() called before Commit()");
    }
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    RTCRayHit rayHit;
    ToEmbree(ray, rayHit.ray);
    rayHit.hit.geomID = RTC_INVALID_GEOMETRY_ID;
    rayHit.hit.primID = RTC_INVALID_GEOMETRY_ID;
    rayHit.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
    rtcIntersect1(scene_, &context, &rayHit);
    if (rayHit.hit.geomID == RTC_INVALID_GEOMETRY_ID) {
        return false;
    }
    hit->t = rayHit.ray.tfar;
    hit->b1 = rayHit.hit.u;
    hit->b2 = rayHit.hit.v;
    hit->geometryId = rayHit.hit.geomID;
    hit->primitiveId = rayHit.hit.primID;
    hit->ng = {rayHit.hit.Ng_x, rayHit.hit.Ng_y, rayHit.hit.Ng_z};
    return true;
}

bool EmbreeRaycaster::Occluded(const Ray& ray) const {
    if (!committed_) {
        throw EmbreeError("Occluded() called before Commit()");
    }
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    RTCRay r;
    ToEmbree(ray, r);
    rtcOccluded1(scene_, &context, &r);
    // Embree marks an occluded ray by setting tfar to -inf.
    return r.tfar < 0.0f;
}

} // namespace aether::rt
