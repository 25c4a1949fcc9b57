#include "texture/texture.h"

namespace aether::rt {

namespace {

Texture::Variant Make(const TextureDesc& desc) {
    if (desc.type == TextureDesc::Type::Checkerboard) {
        return CheckerboardTexture(desc);
    }
    return BitmapTexture(desc);
}

} // namespace

Texture::Texture(const TextureDesc& desc) : texture_(Make(desc)) {}

std::vector<Texture> BuildTextures(const SceneDescription& scene) {
    std::vector<Texture> textures;
    textures.reserve(scene.textures.size());
    for (const TextureDesc& desc : scene.textures) {
        textures.emplace_back(desc);
    }
    return textures;
}

} // namespace aether::rt
