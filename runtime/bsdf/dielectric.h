// Smooth dielectric interface (Mitsuba's `dielectric`): Dirac reflection and refraction lobes
// weighted by the dielectric Fresnel term. Eval is 0 everywhere; SpecularWeights gives the
// weights of the two lobes and the refracted direction.
#pragma once

#include "bsdf/bsdf_flags.h"
#include "bsdf/fresnel.h"
#include "math/rgb.h"
#include "math/vector.h"

namespace aether::rt {

struct DielectricLobes {
    Rgb reflection;   // towards Reflect(wo, +z)
    Rgb transmission; // towards `refracted`
    Vec3f refracted;  // 0 under total internal reflection
};

class DielectricBsdf {
public:
    // eta = n_int / n_ext.
    DielectricBsdf(float eta, Rgb specularReflectance, Rgb specularTransmittance)
        : eta_(eta), specularReflectance_(specularReflectance),
          specularTransmittance_(specularTransmittance) {}

    Rgb Eval(Vec3f, Vec3f, TransportMode) const { return Rgb(0); }
    BsdfFlags Flags() const {
        return BsdfFlags::Reflection | BsdfFlags::Transmission | BsdfFlags::Specular;
    }
    void SetSpecularReflectance(Rgb value) { specularReflectance_ = value; }
    void SetSpecularTransmittance(Rgb value) { specularTransmittance_ = value; }

    DielectricLobes SpecularWeights(Vec3f wo, TransportMode mode) const {
        const FresnelDielectricResult fr = FresnelDielectric(wo.z, eta_);
        DielectricLobes lobes;
        lobes.reflection = specularReflectance_ * fr.reflectance;
        if (fr.cosThetaT != 0) {
            // Radiance is compressed into the smaller solid angle on the denser side.
            const float scale = mode == TransportMode::Radiance ? fr.etaTi * fr.etaTi : 1.0f;
            lobes.transmission = specularTransmittance_ * ((1 - fr.reflectance) * scale);
            lobes.refracted = Refract(wo, {0, 0, 1}, fr.cosThetaT, fr.etaTi);
        }
        return lobes;
    }

private:
    float eta_;
    Rgb specularReflectance_, specularTransmittance_;
};

} // namespace aether::rt
