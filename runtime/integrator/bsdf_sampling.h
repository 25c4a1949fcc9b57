// Sampling the materials' directions for the BSDF-bounce strategy, in the local shading frame
// (+z the shading normal, wo towards the previous vertex). Lambertian reflection: cosine-
// weighted directions (Malley's method over the concentric disk, as Mitsuba). Rough conductors:
// visible normals reflected (Heitz 2018). Smooth conductors, dielectrics and plastic coatings:
// their Dirac lobes, one chosen in proportion to its weight. Plastics choose between coating
// and base by the coating's reflectance at wo. Rough dielectrics: a visible normal, then
// reflection or refraction by its Fresnel reflectance (Walter et al. 2007, as Mitsuba). Two-
// sided materials: the side facing wo. As in pbrt-v4, one uniform (uc) chooses the lobe and
// two (u) the direction in it, so no uniform is stretched to serve both.
#pragma once

#include "bsdf/bsdf.h"
#include "math/rgb.h"
#include "math/vector.h"

#include <optional>

namespace aether::rt {

struct BsdfSample {
    Vec3f wi;
    // Per unit solid angle; for a Dirac lobe the probability of having chosen it.
    float pdf;
    Rgb weight; // f |cos θi| / pdf (the Dirac's weight over its probability)
    bool delta;
};

std::optional<BsdfSample> SampleBsdfDirection(const Bsdf& bsdf, Vec3f wo, float uc, Vec2f u);
// The density of the lobes that are not Dirac deltas, per unit solid angle, times the
// probability of choosing them: what another strategy's direction is compared with.
float BsdfDirectionPdf(const Bsdf& bsdf, Vec3f wo, Vec3f wi);

} // namespace aether::rt
