// Mitsuba's `envmap` emitter: a latitude-longitude image at infinity, +y up in the emitter's
// frame, looked up with Mitsuba's mapping (u = atan2(x, -z) / 2π, v = acos(y) / π, half-texel
// shift in u, bilinear filtering, periodic in u) and multiplied by `scale`.
#pragma once

#include "math/rgb.h"
#include "math/transform.h"
#include "math/vector.h"

#include <string>
#include <vector>

namespace aether::rt {

class EnvmapEmitter {
public:
    // The image in linear RGB; 1-channel images are grey. Errors are SceneErrors.
    EnvmapEmitter(const std::string& filename, float scale, const Transform& toWorld);
    // An image already in memory: width * height RGB triples, row by row from the top.
    EnvmapEmitter(int width, int height, std::vector<Rgb> pixels, float scale,
                  const Transform& toWorld);

    // Radiance arriving along a ray that escapes the scene in world direction `dir`.
    Rgb Le(Vec3f dir) const;

    // For importance sampling: the image's size, a texel (times scale), and the map between
    // world directions and the lookup coordinates (s, t) in [0, 1)^2 whose grid points
    // ((x + 0.5) / Width(), y / (Height() - 1)) are the texels Le interpolates between.
    int Width() const { return paddedWidth_ - 1; }
    int Height() const { return height_; }
    Rgb Texel(int x, int y) const {
        return texels_[static_cast<std::size_t>(y) * paddedWidth_ + (x % Width())] * scale_;
    }
    Vec2f LookupFromDirection(Vec3f dir) const;
    Vec3f DirectionFromLookup(Vec2f st) const;

private:
    void Pad(int width, int height, const std::vector<Rgb>& pixels);

    // One extra column repeats the first, so that interpolation wraps around in u.
    int paddedWidth_ = 0, height_ = 0;
    std::vector<Rgb> texels_;
    float scale_;
    Transform worldToLocal_, localToWorld_;
};

} // namespace aether::rt
