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

private:
    void Pad(int width, int height, const std::vector<Rgb>& pixels);

    // One extra column repeats the first, so that interpolation wraps around in u.
    int paddedWidth_ = 0, height_ = 0;
    std::vector<Rgb> texels_;
    float scale_;
    Transform worldToLocal_;
};

} // namespace aether::rt
