// Rough plastic (Mitsuba's `roughplastic`): a diffuse base under a rough dielectric coating
// with isotropic roughness, one-sided. The coating's transmittance per incident angle and its
// internal diffuse reflectance are precomputed at construction with Mitsuba's quadrature
// (Gauss-Legendre over visible normals) and table resolution, so values agree with Mitsuba's.
#pragma once

#include "bsdf/bsdf_flags.h"
#include "bsdf/microfacet.h"
#include "math/rgb.h"
#include "math/vector.h"

#include <array>

namespace aether::rt {

class RoughPlasticBsdf {
public:
    static constexpr int kTableSize = 64;

    // eta = n_int / n_ext; the distribution must be isotropic.
    RoughPlasticBsdf(MicrofacetDistribution distrib, float eta, Rgb diffuseReflectance,
                     Rgb specularReflectance, bool nonlinear);

    Rgb Eval(Vec3f wo, Vec3f wi, TransportMode mode) const;
    BsdfFlags Flags() const {
        return BsdfFlags::Reflection | BsdfFlags::Diffuse | BsdfFlags::Glossy;
    }
    void SetDiffuseReflectance(Rgb value) { diffuseReflectance_ = value; }
    void SetSpecularReflectance(Rgb value) { specularReflectance_ = value; }

    // Fraction of light arriving at cosine cosTheta that enters the coating.
    float ExternalTransmittance(float cosTheta) const;
    float InternalReflectance() const { return internalReflectance_; }
    const MicrofacetDistribution& Distribution() const { return distrib_; }

private:
    MicrofacetDistribution distrib_;
    float eta_, invEta2_;
    Rgb diffuseReflectance_, specularReflectance_;
    bool nonlinear_;
    std::array<float, kTableSize> externalTransmittance_{};
    float internalReflectance_ = 0;
};

} // namespace aether::rt
