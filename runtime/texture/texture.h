// The textures a scene declares, a closed set dispatched without virtual calls, indexed as
// SceneDescription::textures (the index a ColorParam holds).
#pragma once

#include "math/rgb.h"
#include "math/vector.h"
#include "scene/scene_description.h"
#include "texture/bitmap.h"
#include "texture/checkerboard.h"

#include <variant>
#include <vector>

namespace aether::rt {

class Texture {
public:
    using Variant = std::variant<BitmapTexture, CheckerboardTexture>;

    explicit Texture(Variant texture) : texture_(std::move(texture)) {}
    explicit Texture(const TextureDesc& desc);

    // The value at a surface's uv (before the texture's own to_uv).
    Rgb Eval(Vec2f uv) const {
        return std::visit([&](const auto& t) { return t.Eval(uv); }, texture_);
    }

private:
    Variant texture_;
};

// Every texture of the scene, bitmaps read from their files.
std::vector<Texture> BuildTextures(const SceneDescription& scene);

} // namespace aether::rt
