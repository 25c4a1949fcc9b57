// Mitsuba's `constant` emitter: the same radiance from every direction at infinity.
#pragma once

#include "math/rgb.h"
#include "math/vector.h"

namespace aether::rt {

class ConstantEmitter {
public:
    explicit ConstantEmitter(Rgb radiance) : radiance_(radiance) {}

    // Radiance arriving along a ray that escapes the scene in direction `dir`.
    Rgb Le(Vec3f) const { return radiance_; }

private:
    Rgb radiance_;
};

} // namespace aether::rt
