#include "bsdf/bsdf.h"

#include "scene/scene_error.h"

#include <string>
#include <vector>

namespace aether::rt {

namespace {

// The constant value of a colour parameter. A texture is recorded in `textured` (it is
// evaluated per surface point, see material.h); without that list it is an error, since the
// caller evaluates without a uv.
Rgb Constant(const BsdfDesc& desc, ColorSlot slot, TexturedSlots* textured) {
    static constexpr const char* kNames[] = {"reflectance", "diffuse_reflectance",
                                             "specular_reflectance", "specular_transmittance"};
    const ColorParam* params[] = {&desc.reflectance, &desc.diffuseReflectance,
                                  &desc.specularReflectance, &desc.specularTransmittance};
    const auto i = static_cast<std::size_t>(slot);
    const ColorParam& param = *params[i];
    const char* name = kNames[i];
    if (param.texture < 0) {
        return param.value;
    }
    if (!textured) {
        throw SceneError(desc.where, std::string("textured '") + name
                                         + "' needs the surface's uv: build the BSDF as a "
                                           "Material (BuildMaterial) to evaluate it");
    }
    textured->push_back({slot, param.texture});
    return Rgb(0);
}

MicrofacetDistribution Distribution(const BsdfDesc& desc) {
    return {desc.distribution, desc.alphaU, desc.alphaV};
}

OneSidedBsdf BuildOneSided(const BsdfDesc& desc, TexturedSlots* textured) {
    const auto color = [&](ColorSlot slot) { return Constant(desc, slot, textured); };
    using Type = BsdfDesc::Type;
    const float eta = desc.intIor / desc.extIor;
    switch (desc.type) {
    case Type::Diffuse:
        return DiffuseBsdf(color(ColorSlot::Reflectance));
    case Type::Conductor:
        return ConductorBsdf(desc.eta, desc.k, color(ColorSlot::SpecularReflectance));
    case Type::RoughConductor:
        return RoughConductorBsdf(Distribution(desc), desc.eta, desc.k,
                                  color(ColorSlot::SpecularReflectance));
    case Type::Dielectric:
        return DielectricBsdf(eta, color(ColorSlot::SpecularReflectance),
                              color(ColorSlot::SpecularTransmittance));
    case Type::RoughDielectric:
        return RoughDielectricBsdf(Distribution(desc), eta, color(ColorSlot::SpecularReflectance),
                                   color(ColorSlot::SpecularTransmittance));
    case Type::Plastic:
        return PlasticBsdf(eta, color(ColorSlot::DiffuseReflectance),
                           color(ColorSlot::SpecularReflectance), desc.nonlinear);
    case Type::RoughPlastic:
        return RoughPlasticBsdf(Distribution(desc), eta, color(ColorSlot::DiffuseReflectance),
                                color(ColorSlot::SpecularReflectance), desc.nonlinear);
    case Type::TwoSided:
        break;
    }
    throw SceneError(desc.where, "a twosided BSDF cannot contain another one");
}

} // namespace

Bsdf BuildBsdf(const SceneDescription& scene, int index, TexturedSlots* front,
               TexturedSlots* back) {
    const BsdfDesc& desc = scene.bsdfs.at(static_cast<std::size_t>(index));
    if (desc.type != BsdfDesc::Type::TwoSided) {
        return Bsdf(
            std::visit([](auto&& m) -> Bsdf::Variant { return m; }, BuildOneSided(desc, front)));
    }
    const BsdfDesc& frontDesc = scene.bsdfs.at(static_cast<std::size_t>(desc.front));
    const BsdfDesc& backDesc = scene.bsdfs.at(static_cast<std::size_t>(desc.back));
    return Bsdf(TwoSidedBsdf(BuildOneSided(frontDesc, front), BuildOneSided(backDesc, back)));
}

std::vector<Bsdf> BuildBsdfs(const SceneDescription& scene) {
    std::vector<Bsdf> bsdfs;
    bsdfs.reserve(scene.bsdfs.size());
    for (std::size_t i = 0; i < scene.bsdfs.size(); ++i) {
        bsdfs.push_back(BuildBsdf(scene, static_cast<int>(i)));
    }
    return bsdfs;
}

} // namespace aether::rt
