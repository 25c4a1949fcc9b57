#include "bsdf/material.h"

#include "scene/scene_error.h"

#include <type_traits>
#include <utility>
#include <variant>

namespace aether::rt {

namespace {

template <typename M>
void SetColor(M& material, ColorSlot slot, Rgb value) {
    // BuildBsdf lists only the slots a material reads, so every case finds its setter.
    switch (slot) {
    case ColorSlot::Reflectance:
        if constexpr (requires { material.SetReflectance(value); }) {
            material.SetReflectance(value);
        }
        break;
    case ColorSlot::DiffuseReflectance:
        if constexpr (requires { material.SetDiffuseReflectance(value); }) {
            material.SetDiffuseReflectance(value);
        }
        break;
    case ColorSlot::SpecularReflectance:
        if constexpr (requires { material.SetSpecularReflectance(value); }) {
            material.SetSpecularReflectance(value);
        }
        break;
    case ColorSlot::SpecularTransmittance:
        if constexpr (requires { material.SetSpecularTransmittance(value); }) {
            material.SetSpecularTransmittance(value);
        }
        break;
    }
}

void SetOneSided(OneSidedBsdf& side, ColorSlot slot, Rgb value) {
    std::visit([&](auto& m) { SetColor(m, slot, value); }, side);
}

} // namespace

Material::Material(Bsdf bsdf, const TexturedSlots& front, const TexturedSlots& back,
                   std::span<const Texture> textures)
    : bsdf_(std::move(bsdf)) {
    const auto bind = [&](const TexturedSlots& slots, bool isBack) {
        for (const TexturedSlot& s : slots) {
            bindings_.at(static_cast<size_t>(count_++)) = {
                s.slot, isBack, &textures[static_cast<size_t>(s.texture)]};
        }
    };
    bind(front, false);
    bind(back, true);
}

Bsdf Material::At(Vec2f uv) const {
    Bsdf bsdf = bsdf_;
    for (int i = 0; i < count_; ++i) {
        const Binding& b = bindings_[static_cast<size_t>(i)];
        const Rgb value = b.texture->Eval(uv);
        std::visit(
            [&](auto& m) {
                if constexpr (std::is_same_v<std::decay_t<decltype(m)>, TwoSidedBsdf>) {
                    SetOneSided(m.Side(b.back), b.slot, value);
                } else {
                    SetColor(m, b.slot, value);
                }
            },
            bsdf.MutableMaterial());
    }
    return bsdf;
}

Material BuildMaterial(const SceneDescription& scene, int index,
                       std::span<const Texture> textures) {
    TexturedSlots front, back;
    Bsdf bsdf = BuildBsdf(scene, index, &front, &back);
    for (const TexturedSlots* slots : {&front, &back}) {
        for (const TexturedSlot& s : *slots) {
            if (s.texture < 0 || static_cast<size_t>(s.texture) >= textures.size()) {
                throw SceneError(scene.bsdfs.at(static_cast<size_t>(index)).where,
                                 "a textured parameter refers to a texture that was not built");
            }
        }
    }
    return Material(std::move(bsdf), front, back, textures);
}

std::vector<Material> BuildMaterials(const SceneDescription& scene,
                                     std::span<const Texture> textures) {
    std::vector<Material> materials;
    materials.reserve(scene.bsdfs.size());
    for (size_t i = 0; i < scene.bsdfs.size(); ++i) {
        materials.push_back(BuildMaterial(scene, static_cast<int>(i), textures));
    }
    return materials;
}

} // namespace aether::rt
