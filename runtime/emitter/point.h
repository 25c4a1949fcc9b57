// Mitsuba's `point` emitter: isotropic intensity I (power per solid angle) from one position.
// It is a Dirac in position, so it has no radiance to look up: what arrives at p is the
// delta weight I / r² along the single direction towards the light.
#pragma once

#include "math/rgb.h"
#include "math/vector.h"

namespace aether::rt {

struct PointLightSample {
    Rgb li;         // I / r²
    Vec3f wi;       // unit direction from the receiving point to the light
    float distance; // r
};

class PointEmitter {
public:
    PointEmitter(Vec3f position, Rgb intensity) : position_(position), intensity_(intensity) {}

    PointLightSample SampleLi(Vec3f p) const {
        const Vec3f d = position_ - p;
        const float r2 = LengthSquared(d);
        if (r2 == 0) {
            return {Rgb(0), {0, 0, 1}, 0};
        }
        const float r = std::sqrt(r2);
        return {intensity_ / r2, d / r, r};
    }
    Vec3f Position() const { return position_; }
    Rgb Intensity() const { return intensity_; }

private:
    Vec3f position_;
    Rgb intensity_;
};

} // namespace aether::rt
