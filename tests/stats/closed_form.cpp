#include "closed_form.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace aether::stats {
namespace {

constexpr double kPi = std::numbers::pi;

// phi / (2 pi) in [0, 1).
double PhiToU(double y, double x) {
    double u = std::atan2(y, x) / (2 * kPi);
    return u < 0 ? u + 1 : u;
}

Vec3d FromSinCos(double sin2Theta, double cosTheta, double u1) {
    double sinTheta = std::sqrt(std::max(0.0, sin2Theta)), phi = 2 * kPi * u1;
    return {sinTheta * std::cos(phi), sinTheta * std::sin(phi), cosTheta};
}

double Sin2Theta(Vec3d x) {
    return x.x * x.x + x.y * x.y;
}

// A strategy for normals from three pieces: (u0 -> sin^2, cos theta, density), the density of a
// normal, and u0 of a normal.
struct NormalSampler {
    double (*sin2)(double u0, double alpha);
    double (*cos)(double u0, double alpha);
    double (*sampledPdf)(double u0, double alpha);
    double (*pdf)(Vec3d h, double alpha);
    double (*u0)(Vec3d h, double alpha);
};

// Beckmann: tan^2 theta = -alpha^2 log(1 - u0), D cos = exp(-tan^2 / alpha^2) / (pi alpha^2 cos^3).
const NormalSampler kBeckmann = {
    [](double u0, double a) {
        double t = -a * a * std::log1p(-u0);
        return std::isinf(t) ? 1.0 : t / (1 + t);
    },
    [](double u0, double a) { return 1 / std::sqrt(1 - a * a * std::log1p(-u0)); },
    [](double u0, double a) {
        double c = 1 / std::sqrt(1 - a * a * std::log1p(-u0));
        return c > 0 ? (1 - u0) / (kPi * a * a * c * c * c) : 0.0;
    },
    [](Vec3d h, double a) {
        if (!(h.z > 0))
            return 0.0;
        double tan2 = Sin2Theta(h) / (h.z * h.z);
        return std::exp(-tan2 / (a * a)) / (kPi * a * a * h.z * h.z * h.z);
    },
    [](Vec3d h, double a) { return -std::expm1(-Sin2Theta(h) / (h.z * h.z) / (a * a)); },
};

// GGX: tan^2 theta = alpha^2 u0 / (1 - u0), D cos = alpha^2 cos / (pi (alpha^2 cos^2 + sin^2)^2);
// written through d = 1 + (alpha^2 - 1) u0 so u0 = 1 stays finite.
const NormalSampler kGGX = {
    [](double u0, double a) { return a * a * u0 / (1 + (a * a - 1) * u0); },
    [](double u0, double a) { return std::sqrt((1 - u0) / (1 + (a * a - 1) * u0)); },
    [](double u0, double a) {
        double d = 1 + (a * a - 1) * u0;
        return std::sqrt((1 - u0) / d) * d * d / (kPi * a * a);
    },
    [](Vec3d h, double a) {
        if (!(h.z > 0))
            return 0.0;
        double s = a * a * h.z * h.z + Sin2Theta(h);
        return a * a * h.z / (kPi * s * s);
    },
    [](Vec3d h, double a) {
        double s2 = Sin2Theta(h);
        return s2 / (a * a * h.z * h.z + s2);
    },
};

DirectionStrategy Normals(const char* name, const NormalSampler& n, double alpha) {
    DirectionStrategy s;
    s.name = std::string(name) + " alpha=" + std::to_string(alpha);
    s.sample = [n, alpha](Vec2d u) -> std::optional<DirectionSample> {
        return DirectionSample{FromSinCos(n.sin2(u.x, alpha), n.cos(u.x, alpha), u.y),
                               n.sampledPdf(u.x, alpha)};
    };
    s.pdf = [n, alpha](Vec3d h) { return n.pdf(h, alpha); };
    s.invert = [n, alpha](Vec3d h, Vec2d* u) {
        if (!(h.z > 0))
            return 0;
        u[0] = {n.u0(h, alpha), PhiToU(h.y, h.x)};
        return 1;
    };
    return s;
}

} // namespace

DirectionStrategy CosineHemisphere() {
    DirectionStrategy s;
    s.name = "cosine hemisphere";
    s.sample = [](Vec2d u) -> std::optional<DirectionSample> {
        double z = std::sqrt(1 - u.x);
        return DirectionSample{FromSinCos(u.x, z, u.y), z / kPi};
    };
    s.pdf = [](Vec3d x) { return x.z > 0 ? x.z / kPi : 0.0; };
    s.invert = [](Vec3d x, Vec2d* u) {
        if (!(x.z >= 0))
            return 0;
        u[0] = {Sin2Theta(x), PhiToU(x.y, x.x)};
        return 1;
    };
    return s;
}

DirectionStrategy UniformHemisphere() {
    DirectionStrategy s;
    s.name = "uniform hemisphere";
    s.sample = [](Vec2d u) -> std::optional<DirectionSample> {
        return DirectionSample{FromSinCos((1 - u.x) * (1 + u.x), u.x, u.y), 1 / (2 * kPi)};
    };
    s.pdf = [](Vec3d x) { return x.z >= 0 ? 1 / (2 * kPi) : 0.0; };
    s.invert = [](Vec3d x, Vec2d* u) {
        if (!(x.z >= 0))
            return 0;
        u[0] = {x.z, PhiToU(x.y, x.x)};
        return 1;
    };
    return s;
}

DirectionStrategy UniformSphere() {
    DirectionStrategy s;
    s.name = "uniform sphere";
    s.sample = [](Vec2d u) -> std::optional<DirectionSample> {
        double z = 1 - 2 * u.x;
        return DirectionSample{FromSinCos(4 * u.x * (1 - u.x), z, u.y), 1 / (4 * kPi)};
    };
    s.pdf = [](Vec3d) { return 1 / (4 * kPi); };
    s.invert = [](Vec3d x, Vec2d* u) {
        u[0] = {(1 - x.z) / 2, PhiToU(x.y, x.x)};
        return 1;
    };
    return s;
}

DirectionStrategy UniformCone(double cosThetaMax) {
    DirectionStrategy s;
    s.name = "uniform cone cos_max=" + std::to_string(cosThetaMax);
    double width = 1 - cosThetaMax, density = 1 / (2 * kPi * width);
    s.sample = [=](Vec2d u) -> std::optional<DirectionSample> {
        double oneMinusZ = u.x * width;
        return DirectionSample{FromSinCos(oneMinusZ * (2 - oneMinusZ), 1 - oneMinusZ, u.y),
                               density};
    };
    s.pdf = [=](Vec3d x) { return x.z >= cosThetaMax ? density : 0.0; };
    s.invert = [=](Vec3d x, Vec2d* u) {
        if (!(x.z >= cosThetaMax))
            return 0;
        // 1 - z as sin^2 / (1 + z): no cancellation near the axis.
        u[0] = {Sin2Theta(x) / (1 + x.z) / width, PhiToU(x.y, x.x)};
        return 1;
    };
    return s;
}

DirectionStrategy BeckmannNormals(double alpha) {
    return Normals("Beckmann normals", kBeckmann, alpha);
}

DirectionStrategy GGXNormals(double alpha) {
    return Normals("GGX normals", kGGX, alpha);
}

DirectionStrategy PhongLobe(double n) {
    DirectionStrategy s;
    s.name = "Phong n=" + std::to_string(n);
    s.sample = [n](Vec2d u) -> std::optional<DirectionSample> {
        double z = std::pow(u.x, 1 / (n + 1));
        return DirectionSample{FromSinCos((1 - z) * (1 + z), z, u.y),
                               (n + 1) * std::pow(u.x, n / (n + 1)) / (2 * kPi)};
    };
    s.pdf = [n](Vec3d x) { return x.z >= 0 ? (n + 1) * std::pow(x.z, n) / (2 * kPi) : 0.0; };
    s.invert = [n](Vec3d x, Vec2d* u) {
        if (!(x.z >= 0))
            return 0;
        u[0] = {std::pow(x.z, n + 1), PhiToU(x.y, x.x)};
        return 1;
    };
    return s;
}

DirectionStrategy MicrofacetReflection(MicrofacetDistribution distribution, double alpha,
                                       Vec3d wo) {
    DirectionStrategy normals = distribution == MicrofacetDistribution::Beckmann
                                    ? BeckmannNormals(alpha)
                                    : GGXNormals(alpha);
    DirectionStrategy s;
    s.name = "reflection " + normals.name + " cos_o=" + std::to_string(wo.z);
    s.sample = [normals, wo](Vec2d u) -> std::optional<DirectionSample> {
        std::optional<DirectionSample> h = normals.sample(u);
        double cosOH = Dot(wo, h->x);
        if (!(cosOH > 0))
            return std::nullopt;
        Vec3d wi = 2 * cosOH * h->x - wo;
        if (!(wi.z > 0))
            return std::nullopt;
        return DirectionSample{wi, h->pdf / (4 * cosOH)};
    };
    s.pdf = [pdfH = normals.pdf, wo](Vec3d wi) {
        Vec3d sum = wo + wi;
        if (!(wi.z > 0) || !(Dot(sum, sum) > 0))
            return 0.0;
        Vec3d h = Normalize(sum);
        double cosOH = Dot(wo, h);
        return cosOH > 0 ? pdfH(h) / (4 * cosOH) : 0.0;
    };
    s.invert = [invertH = normals.invert, wo](Vec3d wi, Vec2d* u) {
        Vec3d sum = wo + wi;
        if (!(wi.z > 0) || !(Dot(sum, sum) > 0))
            return 0;
        return invertH(Normalize(sum), u);
    };
    return s;
}

PlanarStrategy UniformDisk() {
    PlanarStrategy s;
    s.name = "uniform disk";
    s.sample = [](Vec2d u) -> std::optional<PlanarSample> {
        double r = std::sqrt(u.x), phi = 2 * kPi * u.y;
        return PlanarSample{{r * std::cos(phi), r * std::sin(phi)}, 1 / kPi};
    };
    s.pdf = [](Vec2d p) { return p.x * p.x + p.y * p.y <= 1 ? 1 / kPi : 0.0; };
    s.invert = [](Vec2d p, Vec2d* u) {
        double r2 = p.x * p.x + p.y * p.y;
        if (!(r2 <= 1))
            return 0;
        u[0] = {r2, PhiToU(p.y, p.x)};
        return 1;
    };
    return s;
}

AreaStrategy UniformTriangle(Vec3d v0, Vec3d v1, Vec3d v2) {
    Vec3d e1 = v1 - v0, e2 = v2 - v0, normal = Cross(e1, e2);
    double area = Length(normal) / 2;
    // Barycentrics (b1, b2) of p's projection on the plane: p = v0 + b1 e1 + b2 e2.
    auto barycentrics = [=](Vec3d p) {
        Vec3d d = p - v0;
        double n2 = Dot(normal, normal);
        return Vec2d{Dot(Cross(d, e2), normal) / n2, Dot(Cross(e1, d), normal) / n2};
    };
    AreaStrategy s;
    s.name = "uniform triangle area=" + std::to_string(area);
    s.sample = [=](Vec2d u) -> std::optional<AreaSample> {
        double r = std::sqrt(u.x), b1 = u.y * r, b2 = 1 - r;
        return AreaSample{v0 + b1 * e1 + b2 * e2, 1 / area};
    };
    // Rounding puts samples on an edge up to ~1e-16 outside; 1e-12 admits them, no more.
    s.pdf = [=](Vec3d p) {
        Vec2d b = barycentrics(p);
        return b.x >= -1e-12 && b.y >= -1e-12 && b.x + b.y <= 1 + 1e-12 ? 1 / area : 0.0;
    };
    s.invert = [=](Vec3d p, Vec2d* u) {
        Vec2d b = barycentrics(p);
        double r = 1 - b.y;
        if (!(r > 0))
            return 0;
        u[0] = {r * r, b.x / r};
        return 1;
    };
    return s;
}

} // namespace aether::stats
