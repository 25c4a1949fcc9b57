// Mitsuba 3's `checkerboard` texture: after to_uv, color0 where the fractional parts of u and
// v lie on the same side of 1/2, color1 elsewhere (one 2 x 2 pattern per unit square).
#pragma once

#include "math/rgb.h"
#include "math/transform.h"
#include "math/vector.h"
#include "scene/scene_description.h"

#include <cmath>

namespace aether::rt {

class CheckerboardTexture {
public:
    explicit CheckerboardTexture(const TextureDesc& desc)
        : toUv_(desc.toUv), color0_(desc.color0), color1_(desc.color1) {}

    Rgb Eval(Vec2f uv) const {
        const Vec3f st = toUv_.ApplyPoint({uv.x, uv.y, 0});
        const bool u = st.x - std::floor(st.x) > 0.5f, v = st.y - std::floor(st.y) > 0.5f;
        return u == v ? color0_ : color1_;
    }

private:
    Transform toUv_;
    Rgb color0_, color1_;
};

} // namespace aether::rt
