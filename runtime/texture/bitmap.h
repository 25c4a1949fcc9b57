// Mitsuba 3's `bitmap` texture: texel centres at ((i + 0.5) / width, (j + 0.5) / height) with
// uv (0, 0) the image's top-left corner; bilinear weights between the four nearest texels (or
// the nearest texel alone), indices outside the image wrapped (repeat, mirror or clamp).
// Values are linear: 8- and 16-bit images are decoded from sRGB at load unless `raw`, as
// Mitsuba does before filtering.
#pragma once

#include "math/rgb.h"
#include "math/transform.h"
#include "math/vector.h"
#include "scene/scene_description.h"

#include <vector>

namespace aether::rt {

class BitmapTexture {
public:
    // Reads the image; a missing or unreadable file is a SceneError at the texture.
    explicit BitmapTexture(const TextureDesc& desc);

    Rgb Eval(Vec2f uv) const;
    int Width() const { return width_; }
    int Height() const { return height_; }

private:
    enum class Wrap { Repeat, Mirror, Clamp };

    Rgb Texel(int x, int y) const;

    Transform toUv_;
    Wrap wrap_;
    bool nearest_;
    int width_ = 0, height_ = 0;
    std::vector<Rgb> texels_; // row by row from the top
};

} // namespace aether::rt
