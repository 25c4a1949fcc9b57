// Rough dielectric interface (Mitsuba's `roughdielectric`, Walter et al. 2007): microfacet
// reflection and refraction, both sides. wo.z < 0 means wo lies inside the material.
#pragma once

#include "bsdf/bsdf_flags.h"
#include "bsdf/fresnel.h"
#include "bsdf/microfacet.h"
#include "math/rgb.h"
#include "math/vector.h"

#include <cmath>

namespace aether::rt {

class RoughDielectricBsdf {
public:
    // eta = n_int / n_ext.
    RoughDielectricBsdf(MicrofacetDistribution distrib, float eta, Rgb specularReflectance,
                        Rgb specularTransmittance)
        : distrib_(distrib), eta_(eta), specularReflectance_(specularReflectance),
          specularTransmittance_(specularTransmittance) {}

    Rgb Eval(Vec3f wo, Vec3f wi, TransportMode mode) const {
        const float cosO = wo.z, cosI = wi.z;
        if (cosO == 0 || cosI == 0) {
            return Rgb(0);
        }
        const bool reflect = cosO * cosI > 0;
        // Relative IOR across the interface as seen from wo's side.
        const float eta = cosO > 0 ? eta_ : 1 / eta_;
        Vec3f wm = Normalize(wo + wi * (reflect ? 1.0f : eta));
        wm = std::signbit(wm.z) ? -wm : wm;
        const float d = distrib_.D(wm);
        if (!(d > 0)) {
            // Also where wo + eta wi vanishes (index-matched straight transmission) and the
            // half-vector is undefined.
            return Rgb(0);
        }
        const float f = FresnelDielectric(Dot(wo, wm), eta_).reflectance;
        const float g = distrib_.G(wo, wi, wm);
        if (reflect) {
            return specularReflectance_ * (f * d * g / (4 * std::abs(cosO) * std::abs(cosI)));
        }
        // Generalized half-vector Jacobian; in radiance mode the 1/eta^2 solid-angle
        // compression cancels the eta^2 of the Jacobian.
        const float scale = mode == TransportMode::Radiance ? 1 / (eta * eta) : 1.0f;
        const float dotO = Dot(wo, wm), dotI = Dot(wi, wm);
        const float denom = dotO + eta * dotI;
        const float value =
            std::abs(scale * (1 - f) * d * g * eta * eta * dotO * dotI / (cosO * denom * denom));
        return specularTransmittance_ * (value / std::abs(cosI));
    }
    BsdfFlags Flags() const {
        return BsdfFlags::Reflection | BsdfFlags::Transmission | BsdfFlags::Glossy;
    }
    const MicrofacetDistribution& Distribution() const { return distrib_; }
    float Eta() const { return eta_; }
    void SetSpecularReflectance(Rgb value) { specularReflectance_ = value; }
    void SetSpecularTransmittance(Rgb value) { specularTransmittance_ = value; }

private:
    MicrofacetDistribution distrib_;
    float eta_;
    Rgb specularReflectance_, specularTransmittance_;
};

} // namespace aether::rt
