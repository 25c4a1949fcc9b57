#include "emitter/envmap.h"

#include "film/image_io.h"
#include "scene/scene_error.h"

#include <cmath>
#include <numbers>

namespace aether::rt {

EnvmapEmitter::EnvmapEmitter(const std::string& filename, float scale, const Transform& toWorld)
    : scale_(scale), worldToLocal_(toWorld.Inverse()), localToWorld_(toWorld) {
    const Image image = ReadImage(filename);
    if (image.width < 2 || image.height < 3) {
        throw SceneError({filename, 0}, "an environment map needs at least 2 x 3 pixels");
    }
    std::vector<Rgb> pixels(static_cast<std::size_t>(image.width) * image.height);
    for (std::size_t i = 0; i < pixels.size(); ++i) {
        const float* p = &image.pixels[i * image.channels];
        pixels[i] = image.channels >= 3 ? Rgb(p[0], p[1], p[2]) : Rgb(p[0]);
    }
    Pad(image.width, image.height, pixels);
}

EnvmapEmitter::EnvmapEmitter(int width, int height, std::vector<Rgb> pixels, float scale,
                             const Transform& toWorld)
    : scale_(scale), worldToLocal_(toWorld.Inverse()), localToWorld_(toWorld) {
    Pad(width, height, pixels);
}

void EnvmapEmitter::Pad(int width, int height, const std::vector<Rgb>& pixels) {
    paddedWidth_ = width + 1;
    height_ = height;
    texels_.resize(static_cast<std::size_t>(paddedWidth_) * height);
    for (int y = 0; y < height; ++y) {
        for (int x = 0; x <= width; ++x) {
            texels_[static_cast<std::size_t>(y) * paddedWidth_ + x] =
                pixels[static_cast<std::size_t>(y) * width + (x % width)];
        }
    }
}

Rgb EnvmapEmitter::Le(Vec3f dir) const {
    const Vec3f v = worldToLocal_.ApplyVector(dir);
    constexpr float kInvPi = std::numbers::inv_pi_v<float>;
    float u = std::atan2(v.x, -v.z) * 0.5f * kInvPi;
    float w = std::acos(Min(Max(v.y, -1.0f), 1.0f)) * kInvPi;
    // Texel centres: u is shifted by half a texel; v runs from the top row's centre (pole) to
    // the bottom row's.
    u -= 0.5f / static_cast<float>(paddedWidth_ - 1);
    u -= std::floor(u);
    w -= std::floor(w);
    u *= static_cast<float>(paddedWidth_ - 1);
    w *= static_cast<float>(height_ - 1);
    const int x = Min(static_cast<int>(u), paddedWidth_ - 2);
    const int y = Min(static_cast<int>(w), height_ - 2);
    const float tx = u - static_cast<float>(x), ty = w - static_cast<float>(y);
    const std::size_t i = static_cast<std::size_t>(y) * paddedWidth_ + x;
    const Rgb top = texels_[i] * (1 - tx) + texels_[i + 1] * tx;
    const Rgb bottom = texels_[i + paddedWidth_] * (1 - tx) + texels_[i + paddedWidth_ + 1] * tx;
    return (top * (1 - ty) + bottom * ty) * scale_;
}

Vec2f EnvmapEmitter::LookupFromDirection(Vec3f dir) const {
    const Vec3f v = Normalize(worldToLocal_.ApplyVector(dir));
    constexpr float kInvPi = std::numbers::inv_pi_v<float>;
    float s = std::atan2(v.x, -v.z) * 0.5f * kInvPi;
    s -= std::floor(s);
    return {s, std::acos(Min(Max(v.y, -1.0f), 1.0f)) * kInvPi};
}

Vec3f EnvmapEmitter::DirectionFromLookup(Vec2f st) const {
    constexpr float kPi = std::numbers::pi_v<float>;
    const float phi = 2 * kPi * st.x, theta = kPi * st.y;
    const float sinTheta = std::sin(theta);
    const Vec3f local{sinTheta * std::sin(phi), std::cos(theta), -sinTheta * std::cos(phi)};
    return Normalize(localToWorld_.ApplyVector(local));
}

} // namespace aether::rt
