// Mitsuba's `area` emitter: constant radiance leaving the front side of its shape (the side its
// normal points to), nothing from the back: wrap a shape's BSDF in `twosided` for a two-sided
// surface, but the light stays one-sided as in Mitsuba.
#pragma once

#include "math/rgb.h"
#include "math/vector.h"

namespace aether::rt {

class AreaEmitter {
public:
    AreaEmitter(Rgb radiance, int shape) : radiance_(radiance), shape_(shape) {}

    // Radiance leaving a surface point with normal n in direction w (away from the surface).
    Rgb L(Vec3f n, Vec3f w) const { return Dot(n, w) > 0 ? radiance_ : Rgb(0); }
    int Shape() const { return shape_; }

private:
    Rgb radiance_;
    int shape_;
};

} // namespace aether::rt
