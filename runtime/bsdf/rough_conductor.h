// Rough conductor (Mitsuba's `roughconductor`): the Cook-Torrance microfacet BRDF
// F D G / (4 cos θo cos θi) with the complex-IOR Fresnel term, one-sided.
#pragma once

#include "bsdf/bsdf_flags.h"
#include "bsdf/fresnel.h"
#include "bsdf/microfacet.h"
#include "math/rgb.h"
#include "math/vector.h"

namespace aether::rt {

class RoughConductorBsdf {
public:
    RoughConductorBsdf(MicrofacetDistribution distrib, Rgb eta, Rgb k, Rgb specularReflectance)
        : distrib_(distrib), eta_(eta), k_(k), specularReflectance_(specularReflectance) {}

    Rgb Eval(Vec3f wo, Vec3f wi, TransportMode) const {
        if (wo.z <= 0 || wi.z <= 0) {
            return Rgb(0);
        }
        const Vec3f wm = Normalize(wo + wi);
        const float d = distrib_.D(wm);
        if (d == 0) {
            return Rgb(0);
        }
        const float g = distrib_.G(wo, wi, wm);
        const Rgb f = FresnelConductor(Dot(wo, wm), eta_, k_);
        return f * specularReflectance_ * (d * g / (4 * wo.z * wi.z));
    }
    BsdfFlags Flags() const { return BsdfFlags::Reflection | BsdfFlags::Glossy; }
    const MicrofacetDistribution& Distribution() const { return distrib_; }
    void SetSpecularReflectance(Rgb value) { specularReflectance_ = value; }

private:
    MicrofacetDistribution distrib_;
    Rgb eta_, k_, specularReflectance_;
};

} // namespace aether::rt
