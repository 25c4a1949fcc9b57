// Sampling the materials' directions for the BSDF-bounce strategy, in the local shading frame
// (+z the shading normal, wo towards the previous vertex): Lambertian reflection by cosine-
// weighted directions (Malley's method over the concentric disk, as Mitsuba), rough conductors
// by visible normals reflected (Heitz 2018), two-sided materials by their side facing wo.
// Materials not listed have no sampling strategy yet: SupportsSampling says so before a render.
#pragma once

#include "bsdf/bsdf.h"
#include "math/rgb.h"
#include "math/vector.h"

#include <optional>

namespace aether::rt {

struct BsdfSample {
    Vec3f wi;
    float pdf; // per unit solid angle
};

bool SupportsSampling(const Bsdf& bsdf);
std::optional<BsdfSample> SampleBsdfDirection(const Bsdf& bsdf, Vec3f wo, Vec2f u);
float BsdfDirectionPdf(const Bsdf& bsdf, Vec3f wo, Vec3f wi);

} // namespace aether::rt
