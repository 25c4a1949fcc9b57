// A BSDF whose colour parameters may be textures, pbrt-v4's Material: At(uv) is the Bsdf at a
// surface point, its textured colours evaluated at the hit's uv. The untextured parts (Fresnel
// terms, microfacet tables) are built once; a lookup copies the fixed-size Bsdf and refills
// its textured colours, so it allocates nothing.
#pragma once

#include "bsdf/bsdf.h"
#include "math/rgb.h"
#include "math/vector.h"
#include "scene/scene_description.h"
#include "texture/texture.h"

#include <array>
#include <new>
#include <span>
#include <vector>

namespace aether::rt {

// Room for one Bsdf, built only when a lookup needs it (a textured material's). Unlike
// std::optional<Bsdf>, which GCC clears whole (over 600 bytes) on construction, it costs
// nothing when unused, and paths look up BSDFs several times per vertex.
class BsdfScratch {
public:
    BsdfScratch() {}
    BsdfScratch(const BsdfScratch&) = delete;
    BsdfScratch& operator=(const BsdfScratch&) = delete;
    ~BsdfScratch() {
        if (built_) {
            value_.~Bsdf();
        }
    }
    const Bsdf& Build(Bsdf bsdf) {
        if (built_) {
            value_ = std::move(bsdf);
        } else {
            new (&value_) Bsdf(std::move(bsdf));
            built_ = true;
        }
        return value_;
    }

private:
    union {
        Bsdf value_;
    };
    bool built_ = false;
};

class Material {
public:
    // `bsdf` with the textured slots BuildBsdf listed for its front and back; `textures` are
    // the scene's, as BuildTextures gives them, and must outlive the material.
    Material(Bsdf bsdf, const TexturedSlots& front, const TexturedSlots& back,
             std::span<const Texture> textures);

    Bsdf At(Vec2f uv) const;
    Rgb Eval(Vec3f wo, Vec3f wi, Vec2f uv, TransportMode mode = TransportMode::Radiance) const {
        return At(uv).Eval(wo, wi, mode);
    }
    BsdfFlags Flags() const { return bsdf_.Flags(); }
    bool Textured() const { return count_ > 0; }
    // The Bsdf at uv without a copy when nothing is textured; else At(uv) in `scratch`.
    const Bsdf& AtOrShared(Vec2f uv, BsdfScratch& scratch) const {
        if (count_ == 0) {
            return bsdf_;
        }
        return scratch.Build(At(uv));
    }

private:
    struct Binding {
        ColorSlot slot;
        bool back; // the back of a twosided material
        const Texture* texture;
    };

    Bsdf bsdf_;
    // Four colour slots on each of two sides at most.
    std::array<Binding, 8> bindings_{};
    int count_ = 0;
};

// The material of scene.bsdfs[index]; a texture index outside `textures` is a SceneError.
Material BuildMaterial(const SceneDescription& scene, int index, std::span<const Texture> textures);
std::vector<Material> BuildMaterials(const SceneDescription& scene,
                                     std::span<const Texture> textures);

} // namespace aether::rt
