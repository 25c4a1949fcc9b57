// Code that aethc generated for the standard library, seen as the harness's strategies: the
// generated Sample/PDF/Invert of either precision, converted to and from double at the edges.
#pragma once

#include "strategy_under_test.h"

#include <algorithm>
#include <cstddef>
#include <string>
#include <type_traits>
#include <utility>

namespace aether::stats::generated {

// Room for the preimages of any generated inverter (the concentric disk's writes up to 12):
// the harness's buffer holds kMaxPreimages, so at most that many are copied, and a count above
// it is passed on for the harness to report.
inline constexpr int kPreimageCapacity = 16;

template <class V>
Vec3d ToDouble3(const V& v) {
    return {double(v.x), double(v.y), double(v.z)};
}
template <class V>
Vec2d ToDouble2(const V& v) {
    return {double(v.x), double(v.y)};
}

// `sample(u)`, `pdf(x)` and `invert(x, u*)` call the generated functions with the strategy's
// parameters bound; Float is the generated code's scalar type, V2/V3 its vectors.
template <class Float, class V2, class V3, class Sample, class Pdf, class Invert,
          class PdfOnSupport = std::nullptr_t>
DirectionStrategy Direction(std::string name, Sample sample, Pdf pdf, Invert invert,
                            PdfOnSupport onSupport = nullptr) {
    DirectionStrategy s;
    s.name = std::move(name);
    s.sample = [sample](Vec2d u) -> std::optional<DirectionSample> {
        const auto r = sample(V2{Float(u.x), Float(u.y)});
        return DirectionSample{ToDouble3(r.x), double(r.pdf)};
    };
    s.pdf = [pdf](Vec3d x) { return double(pdf(V3{Float(x.x), Float(x.y), Float(x.z)})); };
    if constexpr (!std::is_null_pointer_v<PdfOnSupport>)
        s.pdfOnSupport = [onSupport](Vec3d x) {
            return double(onSupport(V3{Float(x.x), Float(x.y), Float(x.z)}));
        };
    s.invert = [invert](Vec3d x, Vec2d* u) {
        V2 preimages[kPreimageCapacity];
        const int n = invert(V3{Float(x.x), Float(x.y), Float(x.z)}, preimages);
        for (int i = 0; i < std::min(n, kMaxPreimages); ++i) {
            u[i] = ToDouble2(preimages[i]);
        }
        return n;
    };
    return s;
}

template <class Float, class V2, class Sample, class Pdf, class Invert,
          class PdfOnSupport = std::nullptr_t>
PlanarStrategy Planar(std::string name, Sample sample, Pdf pdf, Invert invert,
                      PdfOnSupport onSupport = nullptr) {
    PlanarStrategy s;
    s.name = std::move(name);
    s.sample = [sample](Vec2d u) -> std::optional<PlanarSample> {
        const auto r = sample(V2{Float(u.x), Float(u.y)});
        return PlanarSample{ToDouble2(r.x), double(r.pdf)};
    };
    s.pdf = [pdf](Vec2d p) { return double(pdf(V2{Float(p.x), Float(p.y)})); };
    if constexpr (!std::is_null_pointer_v<PdfOnSupport>)
        s.pdfOnSupport = [onSupport](Vec2d p) {
            return double(onSupport(V2{Float(p.x), Float(p.y)}));
        };
    s.invert = [invert](Vec2d p, Vec2d* u) {
        V2 preimages[kPreimageCapacity];
        const int n = invert(V2{Float(p.x), Float(p.y)}, preimages);
        for (int i = 0; i < std::min(n, kMaxPreimages); ++i) {
            u[i] = ToDouble2(preimages[i]);
        }
        return n;
    };
    return s;
}

template <class Float, class V2, class V3, class Sample, class Pdf, class Invert,
          class PdfOnSupport = std::nullptr_t>
AreaStrategy Area(std::string name, Sample sample, Pdf pdf, Invert invert,
                  PdfOnSupport onSupport = nullptr) {
    AreaStrategy s;
    s.name = std::move(name);
    s.sample = [sample](Vec2d u) -> std::optional<AreaSample> {
        const auto r = sample(V2{Float(u.x), Float(u.y)});
        return AreaSample{ToDouble3(r.x), double(r.pdf)};
    };
    s.pdf = [pdf](Vec3d p) { return double(pdf(V3{Float(p.x), Float(p.y), Float(p.z)})); };
    if constexpr (!std::is_null_pointer_v<PdfOnSupport>)
        s.pdfOnSupport = [onSupport](Vec3d p) {
            return double(onSupport(V3{Float(p.x), Float(p.y), Float(p.z)}));
        };
    s.invert = [invert](Vec3d p, Vec2d* u) {
        V2 preimages[kPreimageCapacity];
        const int n = invert(V3{Float(p.x), Float(p.y), Float(p.z)}, preimages);
        for (int i = 0; i < std::min(n, kMaxPreimages); ++i) {
            u[i] = ToDouble2(preimages[i]);
        }
        return n;
    };
    return s;
}

// A point p on the sphere (center, radius) as the direction (p - center) / radius: the area
// density times radius^2 is the density in solid angle on the unit sphere.
inline DirectionStrategy SphereInDirections(const AreaStrategy& strategy, Vec3d center,
                                            double radius) {
    DirectionStrategy s;
    s.name = strategy.name + " (directions from the centre)";
    const double r2 = radius * radius;
    s.sample = [=](Vec2d u) -> std::optional<DirectionSample> {
        std::optional<AreaSample> a = strategy.sample(u);
        if (!a)
            return std::nullopt;
        return DirectionSample{(1 / radius) * (a->p - center), a->pdf * r2};
    };
    s.pdf = [=](Vec3d d) { return strategy.pdf(center + radius * d) * r2; };
    if (strategy.pdfOnSupport)
        s.pdfOnSupport = [=](Vec3d d) { return strategy.pdfOnSupport(center + radius * d) * r2; };
    if (strategy.invert)
        s.invert = [=](Vec3d d, Vec2d* u) { return strategy.invert(center + radius * d, u); };
    return s;
}

// A point (x, y, 0) of the z = 0 plane as the planar point (x, y); the densities are the same.
inline PlanarStrategy InPlaneZ0(const AreaStrategy& strategy) {
    PlanarStrategy s;
    s.name = strategy.name + " (z = 0 plane)";
    s.sample = [=](Vec2d u) -> std::optional<PlanarSample> {
        std::optional<AreaSample> a = strategy.sample(u);
        if (!a)
            return std::nullopt;
        return PlanarSample{{a->p.x, a->p.y}, a->pdf};
    };
    s.pdf = [=](Vec2d p) { return strategy.pdf({p.x, p.y, 0}); };
    if (strategy.pdfOnSupport)
        s.pdfOnSupport = [=](Vec2d p) { return strategy.pdfOnSupport({p.x, p.y, 0}); };
    if (strategy.invert)
        s.invert = [=](Vec2d p, Vec2d* u) { return strategy.invert({p.x, p.y, 0}, u); };
    return s;
}

} // namespace aether::stats::generated
