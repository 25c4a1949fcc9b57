#include "hand_written_path.h"

#include "emitter/area.h"
#include "emitter/point.h"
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

// Radiance the surface at `hit` emits in direction w.
Rgb Emitted(const rt::RenderScene& scene, const rt::SurfaceRecord& hit, Vec3f w) {
    if (hit.emitter < 0) {
        return Rgb(0);
    }
    const auto* area =
        std::get_if<rt::AreaEmitter>(&scene.emitters[static_cast<size_t>(hit.emitter)]);
    return area ? area->L(hit.ng, w) : Rgb(0);
}

// The solid-angle density with which emitter sampling picks environment direction w.
float EnvironmentLightPdf(const rt::RenderScene& scene, Vec3f w) {
    const rt::EmitterTable& table = scene.emitterTable;
    float pdf = 0;
    for (int entry : table.Environments()) {
        const int emitter = table.Entry(entry).emitter;
        pdf += table.EnvironmentPMF(emitter)
               * scene.environments[static_cast<size_t>(emitter)]->Pdf(w);
    }
    return pdf;
}

// Sphere lights are sampled through the cone they subtend at the shading point (pbrt-v4's
// Sphere::Sample): the cosine of the cone's half-angle, negative from inside the sphere and
// from points on it (which round to either side), which sample it by area instead.
float ConeCosMax(const rt::Sphere& sphere, Vec3f p) {
    const float sin2 = sphere.radius * sphere.radius / rt::LengthSquared(sphere.center - p);
    return sin2 * (1 + 1e-4f) < 1 ? std::sqrt(1 - sin2) : -1.0f;
}

// A point of the visible cap, uniform in the cone's solid angle: its outward normal.
Vec3f SampleCone(const rt::Sphere& sphere, Vec3f p, float cosMax, Vec2f u) {
    const float sinMax2 = 1 - cosMax * cosMax;
    const float cosTheta = 1 + (cosMax - 1) * u.x;
    const float sinTheta2 = 1 - cosTheta * cosTheta;
    // The angle at the sphere's centre between the axis and the point the direction reaches.
    const float cosAlpha = sinTheta2 / std::sqrt(sinMax2)
                           + cosTheta * std::sqrt(std::max(0.0f, 1 - sinTheta2 / sinMax2));
    const float sinAlpha = std::sqrt(std::max(0.0f, 1 - cosAlpha * cosAlpha));
    const float phi = 2 * kPi * u.y;
    const rt::Frame frame = rt::Frame::FromZ(rt::Normalize(p - sphere.center));
    return frame.ToWorld({sinAlpha * std::cos(phi), sinAlpha * std::sin(phi), cosAlpha});
}

// The density per unit area of the cone sampling above at point x of the sphere (0 on the cap
// hidden from p), given that the sphere was chosen.
float ConeDensity(const rt::Sphere& sphere, float cosMax, Vec3f p, Vec3f x) {
    const Vec3f d = p - x;
    const float dist2 = rt::LengthSquared(d);
    const float cosLight = rt::Dot(rt::Normalize(x - sphere.center), d) / std::sqrt(dist2);
    return cosLight > 0 ? cosLight / (2 * kPi * (1 - cosMax) * dist2) : 0.0f;
}

// The density per unit area with which emitter sampling from p picks the emitter point x that
// a ray found.
float SurfaceLightPdf(const rt::RenderScene& scene, const rt::SurfaceRecord& hit, Vec3f p,
                      Vec3f x) {
    if (const std::optional<rt::Sphere> sphere = scene.raycaster.SphereShape(hit.shape)) {
        const float cosMax = ConeCosMax(*sphere, p);
        if (cosMax >= 0) {
            return scene.emitterTable.ShapePMF(hit.shape, 0) * ConeDensity(*sphere, cosMax, p, x);
        }
    }
    return scene.emitterTable.AreaDensity(hit.shape, hit.primitive);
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
Rgb SampleEmitter(Rays& rays, const rt::RenderScene& scene, Vec3f p, const rt::SurfaceRecord& at,
                  const rt::Bsdf& bsdf, Vec3f wo, float q, rt::Sampler& sampler) {
    const rt::EmitterTable& table = scene.emitterTable;
    float pmf = 0;
    const std::optional<int> entry = table.Sample(sampler.Get1D(), &pmf);
    const Vec2f u = sampler.Get2D();
    if (!entry || !(pmf > 0)) {
        return Rgb(0);
    }
    const rt::EmissivePrimitive& e = table.Entry(*entry);
    if (e.shape < 0 && !e.point) {
        float pdfDirection = 0;
        const Vec3f w =
            scene.environments[static_cast<size_t>(e.emitter)]->Sample(u, &pdfDirection);
        // The radiance is every environment's: the density is their mixture's.
        const float lightPdf = pdfDirection > 0 ? EnvironmentLightPdf(scene, w) : 0.0f;
        const Vec3f wi = at.shading.ToLocal(w);
        if (!(lightPdf > 0)) {
            return Rgb(0);
        }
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
    // The light point, its normal (0 for a point light), radiance towards p and density per
    // unit area (for a point light its probability: no other strategy reaches it).
    Vec3f pl, nl;
    Rgb le;
    float lightPdf = pmf;
    if (e.point) {
        const auto& light =
            std::get<rt::PointEmitter>(scene.emitters[static_cast<size_t>(e.emitter)]);
        pl = light.Position();
        le = light.Intensity();
    } else {
        rt::SurfaceRecord light;
        if (e.sphere) {
            const rt::Sphere sphere = *scene.raycaster.SphereShape(e.shape);
            const float cosMax = ConeCosMax(sphere, p);
            const Vec3f n = cosMax < 0 ? UniformSphere(u) : SampleCone(sphere, p, cosMax, u);
            light = scene.raycaster.SphereSurface(e.shape, n);
            pl = sphere.center + n * sphere.radius;
            lightPdf = pmf * (cosMax < 0 ? 1 / e.area : ConeDensity(sphere, cosMax, p, pl));
        } else {
            // Uniform in area: the square root folds the unit square onto the triangle.
            const float s = std::sqrt(u.x);
            const float b1 = 1 - s, b2 = u.y * s;
            pl = scene.raycaster.TriangleSurface(e.shape, e.primitive, b1, b2, &light);
            lightPdf = pmf / e.area;
        }
        nl = light.ng;
        le = Emitted(scene, light, rt::Normalize(p - pl));
    }
    const Vec3f d = pl - p;
    const float dist2 = rt::LengthSquared(d);
    if (!(dist2 > 0) || !(lightPdf > 0)) {
        return Rgb(0);
    }
    const Vec3f w = d / std::sqrt(dist2);
    // From solid angle at p to area at pl (to a point light's intensity: 1 / d²).
    const float jacobian = (e.point ? 1.0f : rt::AbsDot(nl, w)) / dist2;
    const Vec3f wi = at.shading.ToLocal(w);
    const Rgb f = bsdf.Eval(wo, wi) * (std::abs(wi.z) * jacobian / lightPdf);
    if (f.IsBlack() || le.IsBlack()) {
        return Rgb(0);
    }
    rays.Shadow();
    if (!Unoccluded(scene.raycaster, p, at.ng, pl, nl)) {
        return Rgb(0);
    }
    if (e.point) {
        return f * le;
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
    // The record of the surface a ray found and the point (from the triangle's corners, closer
    // to the surface than o + t d).
    rt::SurfaceRecord hit;
    Vec3f p;
    if (!scene.raycaster.Intersect(ray, &hit, &p)) {
        return environment ? rt::EnvironmentLe(scene.emitters, ray.d) : Rgb(0);
    }
    // Emitters seen directly have no other strategy: their weight is 1.
    Rgb L = Emitted(scene, hit, -ray.d);
    Rgb beta(1);
    // depth: the segments from the camera to the current vertex p.
    for (int depth = 1; depth < segments && hit.material >= 0; ++depth) {
        rt::BsdfScratch scratch; // untextured materials are not copied
        const rt::Bsdf& bsdf =
            scene.materials[static_cast<size_t>(hit.material)].AtOrShared(hit.uv, scratch);
        const Vec3f wo = hit.shading.ToLocal(-ray.d);
        const float q = RouletteProbability(depth, beta);
        L += beta * SampleEmitter(rays, scene, p, hit, bsdf, wo, q, sampler);

        if (q < 1 && !(sampler.Get1D() < q)) {
            break;
        }
        const float uc = sampler.Get1D();
        const std::optional<rt::BsdfSample> s = SampleBsdfDirection(bsdf, wo, uc, sampler.Get2D());
        if (!s || !(s->pdf > 0) || s->weight.IsBlack()) {
            break;
        }
        beta *= s->weight * (1 / q);
        // Per unit solid angle; a Dirac lobe's direction no emitter sample can find.
        const float bsdfPdf = q * s->pdf;
        const Vec3f w = hit.shading.ToWorld(s->wi);
        ray = {OffsetRayOrigin(p, rt::PointError(p), hit.ng, w), w};
        rays.Closest();
        Vec3f next;
        if (!scene.raycaster.Intersect(ray, &hit, &next)) {
            if (environment) {
                const float weight =
                    s->delta ? 1.0f
                             : rt::PowerHeuristic(1, bsdfPdf, 1, EnvironmentLightPdf(scene, w));
                L += beta * rt::EnvironmentLe(scene.emitters, w) * weight;
            }
            break;
        }
        const Vec3f d = next - p;
        const float dist2 = rt::LengthSquared(d);
        const float jacobian = dist2 > 0 ? rt::AbsDot(hit.ng, w) / dist2 : 0.0f;
        if (!(jacobian > 0)) {
            break;
        }
        if (hit.emitter >= 0) {
            const float weight = s->delta
                                     ? 1.0f
                                     : rt::PowerHeuristic(1, bsdfPdf * jacobian, 1,
                                                          SurfaceLightPdf(scene, hit, p, next));
            L += beta * Emitted(scene, hit, -w) * weight;
        }
        p = next;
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
        [&](int x, int y, Vec2f pFilm, rt::Sampler& sampler) {
            return Radiance(rays, scene, maxDepth, pFilm, x, y, sampler);
        },
        log, &stats);
    counts.samples = stats.samples;
    return counts;
}

} // namespace aether::bench
