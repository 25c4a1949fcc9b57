// Lambertian reflection, one-sided (front side +z), as Mitsuba's `diffuse`.
#pragma once

#include "bsdf/bsdf_flags.h"
#include "math/rgb.h"
#include "math/vector.h"

#include <numbers>

namespace aether::rt {

class DiffuseBsdf {
public:
    explicit DiffuseBsdf(Rgb reflectance) : reflectance_(reflectance) {}

    Rgb Eval(Vec3f wo, Vec3f wi, TransportMode) const {
        if (wo.z <= 0 || wi.z <= 0) {
            return Rgb(0);
        }
        return reflectance_ * std::numbers::inv_pi_v<float>;
    }
    BsdfFlags Flags() const { return BsdfFlags::Reflection | BsdfFlags::Diffuse; }
    // Textured materials (see material.h) refill their colours per surface point.
    void SetReflectance(Rgb value) { reflectance_ = value; }

private:
    Rgb reflectance_;
};

} // namespace aether::rt
