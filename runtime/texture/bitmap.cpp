#include "texture/bitmap.h"

#include "film/image_io.h"
#include "scene/scene_error.h"

#include <cmath>

namespace aether::rt {

namespace {

// Drjit's texture wrapping of an integer texel index (what Mitsuba's bitmap uses).
int WrapIndex(int i, int size, bool mirror, bool clamp) {
    if (clamp) {
        return i < 0 ? 0 : (i >= size ? size - 1 : i);
    }
    if (mirror) {
        const int period = 2 * size;
        int m = i % period;
        if (m < 0) {
            m += period;
        }
        return m < size ? m : period - 1 - m;
    }
    const int m = i % size;
    return m < 0 ? m + size : m;
}

} // namespace

BitmapTexture::BitmapTexture(const TextureDesc& desc)
    : toUv_(desc.toUv),
      wrap_(desc.wrapMode == "mirror" ? Wrap::Mirror
                                      : (desc.wrapMode == "clamp" ? Wrap::Clamp : Wrap::Repeat)),
      nearest_(desc.nearestFilter) {
    Image image;
    try {
        image = ReadImage(desc.filename, desc.raw);
    } catch (const SceneError& e) {
        throw SceneError(desc.where, std::string("bitmap texture: ") + e.what());
    }
    if (image.channels != 1 && image.channels != 3 && image.channels != 4) {
        throw SceneError(desc.where, "bitmap texture \"" + desc.filename + "\" has "
                                         + std::to_string(image.channels)
                                         + " channels (expected 1, 3 or 4)");
    }
    width_ = image.width;
    height_ = image.height;
    texels_.reserve(static_cast<size_t>(width_) * static_cast<size_t>(height_));
    const auto c = static_cast<size_t>(image.channels);
    for (size_t i = 0; i < image.pixels.size(); i += c) {
        // A single channel is grey; a fourth (alpha) does not take part in reflectance.
        const float* p = &image.pixels[i];
        texels_.push_back(c == 1 ? Rgb(p[0]) : Rgb(p[0], p[1], p[2]));
    }
}

Rgb BitmapTexture::Texel(int x, int y) const {
    const bool mirror = wrap_ == Wrap::Mirror, clamp = wrap_ == Wrap::Clamp;
    x = WrapIndex(x, width_, mirror, clamp);
    y = WrapIndex(y, height_, mirror, clamp);
    return texels_[static_cast<size_t>(y) * static_cast<size_t>(width_) + static_cast<size_t>(x)];
}

Rgb BitmapTexture::Eval(Vec2f uv) const {
    const Vec3f st = toUv_.ApplyPoint({uv.x, uv.y, 0});
    const float x = st.x * static_cast<float>(width_), y = st.y * static_cast<float>(height_);
    if (nearest_) {
        return Texel(static_cast<int>(std::floor(x)), static_cast<int>(std::floor(y)));
    }
    // Texel centres sit at half-integers.
    const float fx = x - 0.5f, fy = y - 0.5f;
    const float x0 = std::floor(fx), y0 = std::floor(fy);
    const float wx = fx - x0, wy = fy - y0;
    const int ix = static_cast<int>(x0), iy = static_cast<int>(y0);
    return (1 - wy) * ((1 - wx) * Texel(ix, iy) + wx * Texel(ix + 1, iy))
           + wy * ((1 - wx) * Texel(ix, iy + 1) + wx * Texel(ix + 1, iy + 1));
}

} // namespace aether::rt
