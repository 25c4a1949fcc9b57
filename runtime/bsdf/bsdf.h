// The material of a surface, built from a loaded scene's BsdfDesc: a closed set of Mitsuba 3's
// BSDFs dispatched without virtual calls.
//
// Conventions (pbrt's): directions are unit vectors in the local shading frame, +z the shading
// normal; wo points towards the viewer (or the previous path vertex), wi towards the light (the
// next vertex). Eval(wo, wi) is the BSDF value f(wo, wi) itself: the cosine factor |cos θi| is
// *not* included (Mitsuba's eval includes it). Dirac lobes (smooth conductor, dielectric and the
// plastic coating) are never part of Eval; Flags() reports them as Specular and the smooth
// materials give their lobe weights (SpecularWeight / SpecularWeights). Rough materials raise
// alpha below 1e-4 to 1e-4, as Mitsuba does.
#pragma once

#include "bsdf/bsdf_flags.h"
#include "bsdf/two_sided.h"
#include "math/rgb.h"
#include "math/vector.h"
#include "scene/scene_description.h"

#include <variant>
#include <vector>

namespace aether::rt {

class Bsdf {
public:
    using Variant = std::variant<DiffuseBsdf, ConductorBsdf, RoughConductorBsdf, DielectricBsdf,
                                 RoughDielectricBsdf, PlasticBsdf, RoughPlasticBsdf, TwoSidedBsdf>;

    explicit Bsdf(Variant material) : material_(std::move(material)) {}

    Rgb Eval(Vec3f wo, Vec3f wi, TransportMode mode = TransportMode::Radiance) const {
        return std::visit([&](const auto& m) { return m.Eval(wo, wi, mode); }, material_);
    }
    BsdfFlags Flags() const {
        return std::visit([](const auto& m) { return m.Flags(); }, material_);
    }
    const Variant& Material() const { return material_; }
    Variant& MutableMaterial() { return material_; }

private:
    Variant material_;
};

// The colour parameters a texture may drive (those Mitsuba 3 accepts a texture for).
enum class ColorSlot {
    Reflectance,
    DiffuseReflectance,
    SpecularReflectance,
    SpecularTransmittance
};
struct TexturedSlot {
    ColorSlot slot;
    int texture; // index into SceneDescription::textures
};
using TexturedSlots = std::vector<TexturedSlot>;

// The material of scene.bsdfs[index]. Without `front` (and `back`, for the back of a twosided
// material) a textured parameter is a SceneError: a texture could otherwise only be silently
// replaced by a constant. With them, textured parameters are listed there and left black, for
// BuildMaterial to fill in per surface point.
Bsdf BuildBsdf(const SceneDescription& scene, int index, TexturedSlots* front = nullptr,
               TexturedSlots* back = nullptr);
std::vector<Bsdf> BuildBsdfs(const SceneDescription& scene);

} // namespace aether::rt
