// Smooth plastic (Mitsuba's `plastic`): a diffuse base under a smooth dielectric coating,
// one-sided. Eval reports the diffuse part, attenuated by the coating's Fresnel transmission
// both ways and by internal re-reflection; the coating's Dirac mirror lobe is not in Eval and
// its weight is SpecularWeight.
#pragma once

#include "bsdf/bsdf_flags.h"
#include "bsdf/fresnel.h"
#include "math/rgb.h"
#include "math/vector.h"

#include <numbers>

namespace aether::rt {

class PlasticBsdf {
public:
    // eta = n_int / n_ext. `nonlinear` lets internal scattering shift the hue (Mitsuba's option).
    PlasticBsdf(float eta, Rgb diffuseReflectance, Rgb specularReflectance, bool nonlinear)
        : eta_(eta), invEta2_(1 / (eta * eta)), fdrInt_(FresnelDiffuseReflectance(1 / eta)),
          diffuseReflectance_(diffuseReflectance), specularReflectance_(specularReflectance),
          nonlinear_(nonlinear) {}

    Rgb Eval(Vec3f wo, Vec3f wi, TransportMode) const {
        if (wo.z <= 0 || wi.z <= 0) {
            return Rgb(0);
        }
        const float fo = FresnelDielectric(wo.z, eta_).reflectance;
        const float fi = FresnelDielectric(wi.z, eta_).reflectance;
        return Base() * (std::numbers::inv_pi_v<float> * invEta2_ * (1 - fo) * (1 - fi));
    }
    BsdfFlags Flags() const {
        return BsdfFlags::Reflection | BsdfFlags::Diffuse | BsdfFlags::Specular;
    }
    void SetDiffuseReflectance(Rgb value) { diffuseReflectance_ = value; }
    void SetSpecularReflectance(Rgb value) { specularReflectance_ = value; }

    // Weight of the mirror lobe towards (-wo.x, -wo.y, wo.z).
    Rgb SpecularWeight(Vec3f wo) const {
        if (wo.z <= 0) {
            return Rgb(0);
        }
        return specularReflectance_ * FresnelDielectric(wo.z, eta_).reflectance;
    }

private:
    // The diffuse albedo after the geometric series of reflections inside the coating.
    Rgb Base() const {
        const Rgb& r = diffuseReflectance_;
        if (nonlinear_) {
            return {r.r / (1 - r.r * fdrInt_), r.g / (1 - r.g * fdrInt_),
                    r.b / (1 - r.b * fdrInt_)};
        }
        return r / (1 - fdrInt_);
    }

    float eta_, invEta2_, fdrInt_;
    Rgb diffuseReflectance_, specularReflectance_;
    bool nonlinear_;
};

} // namespace aether::rt
