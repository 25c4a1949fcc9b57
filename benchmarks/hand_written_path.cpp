#include "hand_written_path.h"

#include "emitter/area.h"
#include "estimator/mis.h"
#include "integrator/bsdf_sampling.h"
#include "raycast/visibility.h"
#include "render/render_loop.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>
#include <sstream>
#include <variant>

namespace aether::bench {

namespace {

using rt::Rgb;
using rt::Vec2f;
using rt::Vec3f;

constexpr float kPi = std::numbers::pi_v<float>;
// Segments before Russian roulette starts (Mitsuba's rr_depth, the runtime's default).
constexpr int kRouletteDepth = 5;

Vec3f UniformSphere(Vec2f u) {
    const float z = 1 - 2 * u.x;
    const float r = std::sqrt(std::max(0.0f, 1 - z * z));
    const float phi = 2 * kPi * u.y;
    return {r * std::cos(phi), r * std::sin(phi), z};
}

// A triangle's point from its barycentrics is closer to the surface than o + t d.
Vec3f HitPoint(const rt::SurfaceHit& hit, const rt::Ray& ray) {
    return hit.kind == rt::SurfaceHit::Kind::Triangle
               ? hit.p0 * (1 - hit.b1 - hit.b2) + hit.p1 * hit.b1 + hit.p2 * hit.b2
               : ray.o + ray.d * hit.t;
}

// Radiance the surface at `hit` emits in direction w.
Rgb Emitted(const rt::RenderScene& scene, const rt::SurfaceHit& hit, Vec3f w) {
    if (hit.emitter < 0) {
        return Rgb(0);
    }
    const auto* area =
        std::get_if<rt::AreaEmitter>(&scene.emitters[static_cast<size_t>(hit.emitter)]);
    return area ? area->L(hit.ng, w) : Rgb(0);
}

// The solid-angle density with which emitter sampling picks a given environment direction.
float EnvironmentLightPdf(const rt::EmitterTable& table) {
    float pmf = 0;
    for (int entry : table.Environments()) {
        pmf += table.EnvironmentPMF(table.Entry(entry).emitter);
    }
    return pmf / (4 * kPi);
}

// Where the tracer counts its rays: NoRays compiles to nothing (the measured tracer).
struct NoRays {
    void Closest() {}
    void Shadow() {}
};
struct CountRays {
    RayCounts* counts;
    void Closest() { ++counts->closest; }
    void Shadow() { ++counts->shadow; }
};

float RouletteProbability(int depth, Rgb beta) {
    return depth < kRouletteDepth ? 1.0f : std::min(0.95f, beta.MaxComponent());
}

// One emitter sample for the vertex at p: its contribution divided by the throughput, already
// weighted against the BSDF sample that continues the path with probability q.
template <class Rays>
Rgb SampleEmitter(Rays& rays, const rt::RenderScene& scene, Vec3f p, const rt::SurfaceHit& at,
                  const rt::Bsdf& bsdf, Vec3f wo, float q, rt::Sampler& sampler) {
    const rt::EmitterTable& table = scene.emitterTable;
    float pmf = 0;
    const std::optional<int> entry = table.Sample(sampler.Get1D(), &pmf);
    const Vec2f u = sampler.Get2D();
    if (!entry || !(pmf > 0)) {
        return Rgb(0);
    }
    const rt::EmissivePrimitive& e = table.Entry(*entry);
    if (e.shape < 0) {
        const Vec3f w = UniformSphere(u);
        const Vec3f wi = at.shading.ToLocal(w);
        const float lightPdf = pmf / (4 * kPi);
        const Rgb f = bsdf.Eval(wo, wi) * (std::abs(wi.z) / lightPdf);
        const Rgb le = rt::EnvironmentLe(scene.emitters, w);
        if (f.IsBlack() || le.IsBlack()) {
            return Rgb(0);
        }
        rays.Shadow();
        if (scene.raycaster.Occluded({OffsetRayOrigin(p, rt::PointError(p), at.ng, w), w})) {
            return Rgb(0);
        }
        const float bsdfPdf = q * rt::BsdfDirectionPdf(bsdf, wo, wi);
        return f * le * rt::PowerHeuristic(1, lightPdf, 1, bsdfPdf);
    }
    rt::SurfaceHit light;
    Vec3f pl;
    if (e.sphere) {
        const rt::Sphere sphere = *scene.raycaster.SphereShape(e.shape);
        const Vec3f n = UniformSphere(u);
        light = scene.raycaster.SphereSurface(e.shape, n);
        pl = sphere.center + n * sphere.radius;
    } else {
        // Uniform in area: the square root folds the unit square onto the triangle.
        const float s = std::sqrt(u.x);
        const float b1 = 1 - s, b2 = u.y * s;
        light = scene.raycaster.TriangleSurface(e.shape, e.primitive, b1, b2);
        pl = light.p0 * (1 - b1 - b2) + light.p1 * b1 + light.p2 * b2;
    }
    const float lightPdf = pmf / e.area; // per unit area
    const Vec3f d = pl - p;
    const float dist2 = rt::LengthSquared(d);
    if (!(dist2 > 0) || !(lightPdf > 0)) {
        return Rgb(0);
    }
    const Vec3f w = d / std::sqrt(dist2);
    const float jacobian = rt::AbsDot(light.ng, w) / dist2; // solid angle at p to area at pl
    const Rgb le = Emitted(scene, light, -w);
    const Vec3f wi = at.shading.ToLocal(w);
    const Rgb f = bsdf.Eval(wo, wi) * (std::abs(wi.z) * jacobian / lightPdf);
    if (f.IsBlack() || le.IsBlack()) {
        return Rgb(0);
    }
    rays.Shadow();
    if (!Unoccluded(scene.raycaster, p, at.ng, pl, light.ng)) {
        return Rgb(0);
    }
    const float bsdfPdf = q * rt::BsdfDirectionPdf(bsdf, wo, wi) * jacobian;
    return f * le * rt::PowerHeuristic(1, lightPdf, 1, bsdfPdf);
}

template <class Rays>
Rgb Radiance(Rays& rays, const rt::RenderScene& scene, int maxDepth, Vec2f pFilm, int x, int y,
             rt::Sampler& sampler) {
    const int segments = maxDepth < 0 ? 63 : maxDepth;
    const bool environment = !scene.emitterTable.Environments().empty();
    const rt::ThinLensCamera& camera = scene.camera;
    const Vec2f lens = camera.ApertureRadius() > 0 ? sampler.Get2D() : Vec2f{0.5f, 0.5f};
    const Vec2f raster{static_cast<float>(x) + (pFilm.x - std::floor(pFilm.x)),
                       static_cast<float>(y) + (pFilm.y - std::floor(pFilm.y))};
    const rt::CameraRay cameraRay = camera.GenerateRay(raster, lens);
    rt::Ray ray{cameraRay.o, cameraRay.d, cameraRay.tMin, cameraRay.tMax};
    rays.Closest();
    std::optional<rt::SurfaceHit> hit = scene.raycaster.Intersect(ray);
    if (!hit) {
        return environment ? rt::EnvironmentLe(scene.emitters, ray.d) : Rgb(0);
    }
    // Emitters seen directly have no other strategy: their weight is 1.
    Vec3f p = ray.o + ray.d * hit->t;
    Rgb L = Emitted(scene, *hit, -ray.d);
    Rgb beta(1);
    // depth: the segments from the camera to the current vertex p.
    for (int depth = 1; depth < segments && hit->material >= 0; ++depth) {
        const rt::Bsdf bsdf = scene.materials[static_cast<size_t>(hit->material)].At(hit->uv);
        const Vec3f wo = hit->shading.ToLocal(-ray.d);
        const float q = RouletteProbability(depth, beta);
        L += beta * SampleEmitter(rays, scene, p, *hit, bsdf, wo, q, sampler);

        if (q < 1 && !(sampler.Get1D() < q)) {
            break;
        }
        const std::optional<rt::BsdfSample> s = SampleBsdfDirection(bsdf, wo, sampler.Get2D());
        if (!s || !(s->pdf > 0)) {
            break;
        }
        const Rgb f = bsdf.Eval(wo, s->wi);
        if (f.IsBlack()) {
            break;
        }
        beta *= f * (std::abs(s->wi.z) / (q * s->pdf));
        const float bsdfPdf = q * s->pdf; // per unit solid angle
        const Vec3f w = hit->shading.ToWorld(s->wi);
        ray = {OffsetRayOrigin(p, rt::PointError(p), hit->ng, w), w};
        rays.Closest();
        hit = scene.raycaster.Intersect(ray);
        if (!hit) {
            if (environment) {
                const float lightPdf = EnvironmentLightPdf(scene.emitterTable);
                L += beta * rt::EnvironmentLe(scene.emitters, w)
                     * rt::PowerHeuristic(1, bsdfPdf, 1, lightPdf);
            }
            break;
        }
        const Vec3f next = HitPoint(*hit, ray);
        const Vec3f d = next - p;
        const float dist2 = rt::LengthSquared(d);
        const float jacobian = dist2 > 0 ? rt::AbsDot(hit->ng, w) / dist2 : 0.0f;
        if (!(jacobian > 0)) {
            break;
        }
        p = next;
        if (hit->emitter >= 0) {
            const float lightPdf = scene.emitterTable.AreaDensity(hit->shape, hit->primitive);
            L += beta * Emitted(scene, *hit, -w)
                 * rt::PowerHeuristic(1, bsdfPdf * jacobian, 1, lightPdf);
        }
    }
    return L;
}

} // namespace

Rgb HandWrittenPathRadiance(const rt::RenderScene& scene, int maxDepth, Vec2f pFilm, int x, int y,
                            rt::Sampler& sampler) {
    NoRays rays;
    return Radiance(rays, scene, maxDepth, pFilm, x, y, sampler);
}

RayCounts CountHandWrittenPathRays(const rt::RenderScene& scene, int maxDepth, int width,
                                   int height, int spp) {
    RayCounts counts;
    CountRays rays{&counts};
    rt::RenderOptions options;
    options.width = width;
    options.height = height;
    options.samplesPerPixel = spp;
    options.threads = 1; // the counter is not atomic
    std::ostringstream log;
    rt::RenderStats stats;
    rt::Render(
        options,
        [&](Vec2f pFilm, rt::Sampler& sampler) {
            const int x = std::clamp(static_cast<int>(std::floor(pFilm.x)), 0, width - 1);
            const int y = std::clamp(static_cast<int>(std::floor(pFilm.y)), 0, height - 1);
            return Radiance(rays, scene, maxDepth, pFilm, x, y, sampler);
        },
        log, &stats);
    counts.samples = stats.samples;
    return counts;
}

} // namespace aether::bench
