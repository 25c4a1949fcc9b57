// Closest-hit ray casting through the runtime's Embree raycaster against a brute-force loop
// over every triangle (Möller–Trumbore), on the same tessellated sphere and the same rays.
// Report: "embree / brute force" time per ray, for a few mesh sizes.
#include "raycast/embree_raycaster.h"

#include <benchmark/benchmark.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <vector>

using namespace aether::rt;

namespace {

struct Mesh {
    std::vector<Vec3f> positions;
    std::vector<Triangle> triangles;
};

// A unit sphere as a (rings x segments) latitude-longitude grid of triangles.
Mesh MakeSphere(uint32_t rings, uint32_t segments) {
    Mesh m;
    for (uint32_t i = 0; i <= rings; ++i) {
        const float theta = std::numbers::pi_v<float> * float(i) / float(rings);
        for (uint32_t j = 0; j < segments; ++j) {
            const float phi = 2 * std::numbers::pi_v<float> * float(j) / float(segments);
            m.positions.push_back({std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi),
                                   std::cos(theta)});
        }
    }
    for (uint32_t i = 0; i < rings; ++i) {
        for (uint32_t j = 0; j < segments; ++j) {
            const uint32_t a = i * segments + j, b = i * segments + (j + 1) % segments;
            m.triangles.push_back({a, b, a + segments});
            m.triangles.push_back({b, b + segments, a + segments});
        }
    }
    return m;
}

// Rays from random points on a sphere of radius 3 toward random points near the origin.
std::vector<Ray> MakeRays(size_t n) {
    std::mt19937 rng(7);
    std::normal_distribution<float> gauss;
    std::vector<Ray> rays(n);
    for (Ray& r : rays) {
        const Vec3f o = 3.0f * Normalize({gauss(rng), gauss(rng), gauss(rng)});
        const Vec3f target = 0.5f * Vec3f{gauss(rng), gauss(rng), gauss(rng)};
        r = {o, Normalize(target - o)};
    }
    return rays;
}

float BruteForceClosest(const Mesh& m, const Ray& r) {
    float best = std::numeric_limits<float>::infinity();
    for (const Triangle& t : m.triangles) {
        const Vec3f p0 = m.positions[t.v0];
        const Vec3f e1 = m.positions[t.v1] - p0, e2 = m.positions[t.v2] - p0;
        const Vec3f p = Cross(r.d, e2);
        const float det = Dot(e1, p);
        if (std::abs(det) < 1e-12f) {
            continue;
        }
        const float inv = 1.0f / det;
        const Vec3f s = r.o - p0;
        const float b1 = Dot(s, p) * inv;
        const Vec3f q = Cross(s, e1);
        const float b2 = Dot(r.d, q) * inv;
        const float tHit = Dot(e2, q) * inv;
        if (b1 >= 0 && b2 >= 0 && b1 + b2 <= 1 && tHit > r.tMin && tHit < best) {
            best = tHit;
        }
    }
    return best;
}

constexpr size_t kRays = 4096;

void BM_EmbreeClosestHit(benchmark::State& state) {
    const Mesh mesh = MakeSphere(uint32_t(state.range(0)), 2 * uint32_t(state.range(0)));
    const std::vector<Ray> rays = MakeRays(kRays);
    EmbreeRaycaster rc;
    rc.AddTriangleMesh(mesh.positions, mesh.triangles);
    rc.Commit();
    for (auto _ : state) {
        for (const Ray& r : rays) {
            benchmark::DoNotOptimize(rc.Intersect(r));
        }
    }
    state.SetItemsProcessed(int64_t(state.iterations() * kRays));
    state.counters["triangles"] = double(mesh.triangles.size());
}

void BM_BruteForceClosestHit(benchmark::State& state) {
    const Mesh mesh = MakeSphere(uint32_t(state.range(0)), 2 * uint32_t(state.range(0)));
    const std::vector<Ray> rays = MakeRays(kRays);
    for (auto _ : state) {
        for (const Ray& r : rays) {
            benchmark::DoNotOptimize(BruteForceClosest(mesh, r));
        }
    }
    state.SetItemsProcessed(int64_t(state.iterations() * kRays));
    state.counters["triangles"] = double(mesh.triangles.size());
}

} // namespace

BENCHMARK(BM_EmbreeClosestHit)->Arg(4)->Arg(16)->Arg(64);
BENCHMARK(BM_BruteForceClosestHit)->Arg(4)->Arg(16)->Arg(64);
