// Beckmann and GGX (Trowbridge-Reitz) microfacet distributions with anisotropic roughness,
// as Mitsuba 3 defines them (render/microfacet.h): D, the separable Smith masking term (for
// Beckmann Mitsuba's rational approximation of G1, < 0.35 % from the exact one) and sampling of
// visible normals. Directions are in the local shading frame, +z the macro-surface normal.
#pragma once

#include "math/vector.h"
#include "scene/scene_description.h"

namespace aether::rt {

class MicrofacetDistribution {
public:
    // Roughness below 1e-4 is raised to it, as in Mitsuba: the smooth limit is the job of the
    // smooth materials, and smaller alphas overflow D in float.
    static constexpr float kMinAlpha = 1e-4f;

    MicrofacetDistribution(MicrofacetType type, float alphaU, float alphaV)
        : type_(type), alphaU_(Max(alphaU, kMinAlpha)), alphaV_(Max(alphaV, kMinAlpha)) {}

    MicrofacetType Type() const { return type_; }
    float AlphaU() const { return alphaU_; }
    float AlphaV() const { return alphaV_; }

    // Normal distribution D(wm), per unit projected area.
    float D(Vec3f wm) const;
    // Smith masking of direction w by microfacets with normal wm (0 where w sees wm's back).
    float G1(Vec3f w, Vec3f wm) const;
    float G(Vec3f wo, Vec3f wi, Vec3f wm) const { return G1(wo, wm) * G1(wi, wm); }

    // A microfacet normal visible from wo (wo.z > 0), distributed as D_wo(wm) =
    // G1(wo, wm) max(0, wo·wm) D(wm) / wo.z; Mitsuba's mapping of u, so quadratures over u
    // match its precomputed tables.
    Vec3f SampleVisibleNormal(Vec3f wo, Vec2f u) const;
    float VisibleNormalPDF(Vec3f wo, Vec3f wm) const;

private:
    Vec2f SampleVisibleSlope11(float cosTheta, Vec2f u) const;

    MicrofacetType type_;
    float alphaU_, alphaV_;
};

} // namespace aether::rt
