// Closest-hit throughput of Embree 3 on two scenes: the Cornell box of
// examples/scenes/cornell-box (36 triangles) and a generated 1M-triangle sphere, with coherent
// rays (a pinhole camera's rays in scanline order) and incoherent ones (random origins inside
// the scene, random directions). Each is cast three ways: one by one through the runtime's
// EmbreeRaycaster, one by one with rtcIntersect1, and as a stream with rtcIntersect1M (with the
// coherent flag for coherent rays). Report: rays/s per combination, single thread.
#include "raycast/embree_raycaster.h"
#include "scene/scene_loader.h"
#include "sensor/perspective.h"
#include "shapes/shape_mesh.h"

#include <benchmark/benchmark.h>
#include <embree3/rtcore.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <memory>
#include <numbers>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

using namespace aether::rt;

namespace {

constexpr int kRaysPerSide = 256; // 65536 rays per batch

struct Geometry {
    std::vector<Vec3f> positions;
    std::vector<Triangle> triangles;
    Bounds3f bounds;
};

Geometry CornellBox() {
    const SceneDescription scene =
        LoadSceneDescription(std::string(AETHER_EXAMPLE_SCENES_DIR) + "/cornell-box/scene.xml");
    Geometry g;
    for (const ShapeDesc& shape : scene.shapes) {
        const TriangleMesh mesh = BuildShapeMesh(shape);
        const uint32_t base = static_cast<uint32_t>(g.positions.size());
        g.positions.insert(g.positions.end(), mesh.positions.begin(), mesh.positions.end());
        for (const Triangle& t : mesh.triangles) {
            g.triangles.push_back({t.v0 + base, t.v1 + base, t.v2 + base});
        }
    }
    for (Vec3f p : g.positions) {
        g.bounds.Extend(p);
    }
    return g;
}

// A unit sphere as a latitude-longitude grid: 500 rings × 1000 segments = 1M triangles.
Geometry DenseSphere() {
    constexpr uint32_t kRings = 500, kSegments = 1000;
    Geometry g;
    for (uint32_t i = 0; i <= kRings; ++i) {
        const float theta = std::numbers::pi_v<float> * static_cast<float>(i) / kRings;
        for (uint32_t j = 0; j < kSegments; ++j) {
            const float phi = 2 * std::numbers::pi_v<float> * static_cast<float>(j) / kSegments;
            g.positions.push_back({std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi),
                                   std::cos(theta)});
        }
    }
    for (uint32_t i = 0; i < kRings; ++i) {
        for (uint32_t j = 0; j < kSegments; ++j) {
            const uint32_t a = i * kSegments + j, b = i * kSegments + (j + 1) % kSegments;
            g.triangles.push_back({a, b, a + kSegments});
            g.triangles.push_back({b, b + kSegments, a + kSegments});
        }
    }
    g.bounds = {{-1, -1, -1}, {1, 1, 1}};
    return g;
}

const Geometry& Scene(int which) {
    static const Geometry cornell = CornellBox();
    static const Geometry sphere = DenseSphere();
    return which == 0 ? cornell : sphere;
}

// Camera rays in scanline order: the Cornell box's own camera, or one at z = 3 looking at the
// sphere (45° field of view).
std::vector<Ray> CoherentRays(int which) {
    SensorDesc sensor;
    if (which == 0) {
        sensor =
            LoadSceneDescription(std::string(AETHER_EXAMPLE_SCENES_DIR) + "/cornell-box/scene.xml")
                .sensors.at(0);
    } else {
        sensor.toWorld = *Transform::LookAt({0, 0, 3}, {0, 0, 0}, {0, 1, 0});
        sensor.fov = 45;
    }
    sensor.film.width = sensor.film.height = kRaysPerSide;
    const PerspectiveCamera camera(sensor);
    std::vector<Ray> rays;
    for (int y = 0; y < kRaysPerSide; ++y) {
        for (int x = 0; x < kRaysPerSide; ++x) {
            const Vec2f raster{static_cast<float>(x) + 0.5f, static_cast<float>(y) + 0.5f};
            rays.push_back({camera.Position(), camera.DirectionForRaster(raster)});
        }
    }
    return rays;
}

// Random origins inside the scene's bounds (shrunk by 10 %) and uniform random directions.
std::vector<Ray> IncoherentRays(int which) {
    const Bounds3f& b = Scene(which).bounds;
    std::mt19937 rng(11);
    std::uniform_real_distribution<float> u(0.05f, 0.95f);
    std::normal_distribution<float> gauss;
    std::vector<Ray> rays(kRaysPerSide * kRaysPerSide);
    for (Ray& r : rays) {
        const Vec3f t{u(rng), u(rng), u(rng)};
        r.o = b.min + Mul(b.Diagonal(), t);
        r.d = Normalize({gauss(rng), gauss(rng), gauss(rng)});
    }
    return rays;
}

const std::vector<Ray>& Rays(int which, bool coherent) {
    static const std::vector<Ray> rays[2][2] = {{IncoherentRays(0), CoherentRays(0)},
                                                {IncoherentRays(1), CoherentRays(1)}};
    return rays[which][coherent ? 1 : 0];
}

// A bare Embree scene of the same triangles, for the rtcIntersect1 and rtcIntersect1M paths.
class RawScene {
public:
    explicit RawScene(const Geometry& g) : device_(rtcNewDevice(nullptr)) {
        scene_ = rtcNewScene(device_);
        RTCGeometry geom = rtcNewGeometry(device_, RTC_GEOMETRY_TYPE_TRIANGLE);
        auto* v = static_cast<float*>(rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_VERTEX, 0,
                                                              RTC_FORMAT_FLOAT3, 3 * sizeof(float),
                                                              g.positions.size()));
        for (std::size_t i = 0; i < g.positions.size(); ++i) {
            v[3 * i] = g.positions[i].x;
            v[3 * i + 1] = g.positions[i].y;
            v[3 * i + 2] = g.positions[i].z;
        }
        auto* idx = static_cast<uint32_t*>(
            rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                    3 * sizeof(uint32_t), g.triangles.size()));
        std::memcpy(idx, g.triangles.data(), g.triangles.size() * 3 * sizeof(uint32_t));
        rtcCommitGeometry(geom);
        rtcAttachGeometry(scene_, geom);
        rtcReleaseGeometry(geom);
        rtcCommitScene(scene_);
        if (rtcGetDeviceError(device_) != RTC_ERROR_NONE) {
            throw std::runtime_error("Embree failed to build the benchmark scene");
        }
    }
    ~RawScene() {
        rtcReleaseScene(scene_);
        rtcReleaseDevice(device_);
    }
    RawScene(const RawScene&) = delete;
    RawScene& operator=(const RawScene&) = delete;
    RTCScene Get() const { return scene_; }

private:
    RTCDevice device_;
    RTCScene scene_;
};

RTCRayHit ToRayHit(const Ray& r) {
    RTCRayHit rh{};
    rh.ray.org_x = r.o.x;
    rh.ray.org_y = r.o.y;
    rh.ray.org_z = r.o.z;
    rh.ray.dir_x = r.d.x;
    rh.ray.dir_y = r.d.y;
    rh.ray.dir_z = r.d.z;
    rh.ray.tnear = r.tMin;
    rh.ray.tfar = r.tMax;
    rh.ray.mask = 0xffffffffu;
    rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
    return rh;
}

std::string Label(int which, bool coherent) {
    return std::string(which == 0 ? "cornell box" : "1M-triangle sphere")
           + (coherent ? ", coherent" : ", incoherent");
}

void Finish(benchmark::State& state, std::size_t rays, int which, bool coherent, long hits) {
    state.SetItemsProcessed(static_cast<int64_t>(state.iterations() * rays));
    state.counters["hit_fraction"] =
        static_cast<double>(hits) / static_cast<double>(state.iterations() * rays);
    state.SetLabel(Label(which, coherent));
}

void BM_RuntimeIntersect(benchmark::State& state) {
    const int which = static_cast<int>(state.range(0));
    const bool coherent = state.range(1) != 0;
    const Geometry& g = Scene(which);
    const std::vector<Ray>& rays = Rays(which, coherent);
    EmbreeRaycaster rc;
    rc.AddTriangleMesh(g.positions, g.triangles);
    rc.Commit();
    long hits = 0;
    for (auto _ : state) {
        for (const Ray& r : rays) {
            hits += rc.Intersect(r).has_value();
        }
    }
    Finish(state, rays.size(), which, coherent, hits);
}

void BM_RtcIntersect1(benchmark::State& state) {
    const int which = static_cast<int>(state.range(0));
    const bool coherent = state.range(1) != 0;
    const RawScene scene(Scene(which));
    const std::vector<Ray>& rays = Rays(which, coherent);
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    long hits = 0;
    for (auto _ : state) {
        for (const Ray& r : rays) {
            RTCRayHit rh = ToRayHit(r);
            rtcIntersect1(scene.Get(), &context, &rh);
            hits += rh.hit.geomID != RTC_INVALID_GEOMETRY_ID;
        }
    }
    Finish(state, rays.size(), which, coherent, hits);
}

void BM_RtcIntersect1M(benchmark::State& state) {
    const int which = static_cast<int>(state.range(0));
    const bool coherent = state.range(1) != 0;
    const RawScene scene(Scene(which));
    const std::vector<Ray>& rays = Rays(which, coherent);
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    context.flags =
        coherent ? RTC_INTERSECT_CONTEXT_FLAG_COHERENT : RTC_INTERSECT_CONTEXT_FLAG_INCOHERENT;
    std::vector<RTCRayHit> stream(rays.size());
    long hits = 0;
    for (auto _ : state) {
        // Re-initialising the stream is part of the cost a renderer pays per batch.
        for (std::size_t i = 0; i < rays.size(); ++i) {
            stream[i] = ToRayHit(rays[i]);
        }
        rtcIntersect1M(scene.Get(), &context, stream.data(), static_cast<unsigned>(stream.size()),
                       sizeof(RTCRayHit));
        for (const RTCRayHit& rh : stream) {
            hits += rh.hit.geomID != RTC_INVALID_GEOMETRY_ID;
        }
    }
    Finish(state, rays.size(), which, coherent, hits);
}

void Configurations(benchmark::internal::Benchmark* b) {
    for (int which : {0, 1}) {
        for (int coherent : {1, 0}) {
            b->Args({which, coherent});
        }
    }
    b->Unit(benchmark::kMillisecond);
}

} // namespace

BENCHMARK(BM_RuntimeIntersect)->Apply(Configurations);
BENCHMARK(BM_RtcIntersect1)->Apply(Configurations);
BENCHMARK(BM_RtcIntersect1M)->Apply(Configurations);
