// The image being rendered: radiance samples at continuous film positions, each splatted into
// the pixels its filter reaches with the filter's weight; a pixel's value is the weighted mean
// of the samples around it (Mitsuba's and pbrt-v3's reconstruction). Adding a sample allocates
// nothing. One film per thread; Merge() combines them.
#pragma once

#include "film/pixel_filter.h"
#include "math/rgb.h"
#include "math/vector.h"
#include "scene/scene_description.h"

#include <string>
#include <vector>

namespace aether::rt {

class Film {
public:
    Film(int width, int height, PixelFilter filter);
    // The film a scene's <film> describes: its size and reconstruction filter.
    explicit Film(const FilmDesc& desc);

    int Width() const { return width_; }
    int Height() const { return height_; }

    // `pFilm` in pixels: (0, 0) is the top-left corner of the image, pixel (x, y) is centred at
    // (x + 0.5, y + 0.5). Non-finite radiance is dropped (and counted), never averaged in.
    void AddSample(Vec2f pFilm, Rgb radiance);
    void Merge(const Film& other);

    // The reconstructed pixel value (black where no sample reached).
    Rgb Pixel(int x, int y) const;
    // All pixels, row by row from the top, RGB interleaved.
    std::vector<float> Pixels() const;
    long long DroppedSamples() const { return dropped_; }

    // Writes the image atomically; the format follows the extension (.exr, .png, .pfm, .hdr).
    void Write(const std::string& path) const;

private:
    struct Accumulator {
        double r = 0, g = 0, b = 0, weight = 0;
    };

    int width_, height_;
    PixelFilter filter_;
    std::vector<Accumulator> pixels_;
    long long dropped_ = 0;
};

} // namespace aether::rt
