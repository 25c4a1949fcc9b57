#include "bsdf/bsdf.h"

#include "scene/scene_error.h"

#include <string>

namespace aether::rt {

namespace {

Rgb Constant(const BsdfDesc& desc, const ColorParam& param, const char* name) {
    if (param.texture >= 0) {
        throw SceneError(desc.where, std::string("textured '") + name
                                         + "' is not supported by BSDF evaluation");
    }
    return param.value;
}

MicrofacetDistribution Distribution(const BsdfDesc& desc) {
    return {desc.distribution, desc.alphaU, desc.alphaV};
}

OneSidedBsdf BuildOneSided(const BsdfDesc& desc) {
    using Type = BsdfDesc::Type;
    const float eta = desc.intIor / desc.extIor;
    switch (desc.type) {
    case Type::Diffuse:
        return DiffuseBsdf(Constant(desc, desc.reflectance, "reflectance"));
    case Type::Conductor:
        return ConductorBsdf(desc.eta, desc.k,
                             Constant(desc, desc.specularReflectance, "specular_reflectance"));
    case Type::RoughConductor:
        return RoughConductorBsdf(Distribution(desc), desc.eta, desc.k,
                                  Constant(desc, desc.specularReflectance, "specular_reflectance"));
    case Type::Dielectric:
        return DielectricBsdf(eta, Constant(desc, desc.specularReflectance, "specular_reflectance"),
                              Constant(desc, desc.specularTransmittance, "specular_transmittance"));
    case Type::RoughDielectric:
        return RoughDielectricBsdf(
            Distribution(desc), eta,
            Constant(desc, desc.specularReflectance, "specular_reflectance"),
            Constant(desc, desc.specularTransmittance, "specular_transmittance"));
    case Type::Plastic:
        return PlasticBsdf(eta, Constant(desc, desc.diffuseReflectance, "diffuse_reflectance"),
                           Constant(desc, desc.specularReflectance, "specular_reflectance"),
                           desc.nonlinear);
    case Type::RoughPlastic:
        return RoughPlasticBsdf(
            Distribution(desc), eta, Constant(desc, desc.diffuseReflectance, "diffuse_reflectance"),
            Constant(desc, desc.specularReflectance, "specular_reflectance"), desc.nonlinear);
    case Type::TwoSided:
        break;
    }
    throw SceneError(desc.where, "a twosided BSDF cannot contain another one");
}

} // namespace

Bsdf BuildBsdf(const SceneDescription& scene, int index) {
    const BsdfDesc& desc = scene.bsdfs.at(static_cast<std::size_t>(index));
    if (desc.type != BsdfDesc::Type::TwoSided) {
        return Bsdf(std::visit([](auto&& m) -> Bsdf::Variant { return m; }, BuildOneSided(desc)));
    }
    const BsdfDesc& front = scene.bsdfs.at(static_cast<std::size_t>(desc.front));
    const BsdfDesc& back = scene.bsdfs.at(static_cast<std::size_t>(desc.back));
    return Bsdf(TwoSidedBsdf(BuildOneSided(front), BuildOneSided(back)));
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
