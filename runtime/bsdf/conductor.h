// Smooth conductor (Mitsuba's `conductor`): a Dirac mirror lobe weighted by the complex-IOR
// Fresnel term. Eval is 0 everywhere (a delta has no density to evaluate); the weight of the
// mirror direction wi = (-wo.x, -wo.y, wo.z) is SpecularWeight.
#pragma once

#include "bsdf/bsdf_flags.h"
#include "bsdf/fresnel.h"
#include "math/rgb.h"
#include "math/vector.h"

namespace aether::rt {

class ConductorBsdf {
public:
    ConductorBsdf(Rgb eta, Rgb k, Rgb specularReflectance)
        : eta_(eta), k_(k), specularReflectance_(specularReflectance) {}

    Rgb Eval(Vec3f, Vec3f, TransportMode) const { return Rgb(0); }
    BsdfFlags Flags() const { return BsdfFlags::Reflection | BsdfFlags::Specular; }

    // f·|cos θi| / δ of the mirror lobe, i.e. the fraction reflected.
    Rgb SpecularWeight(Vec3f wo) const {
        if (wo.z <= 0) {
            return Rgb(0);
        }
        return FresnelConductor(wo.z, eta_, k_) * specularReflectance_;
    }
    void SetSpecularReflectance(Rgb value) { specularReflectance_ = value; }

private:
    Rgb eta_, k_, specularReflectance_;
};

} // namespace aether::rt
