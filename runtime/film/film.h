// The image being rendered: radiance samples at continuous film positions, each splatted into
// the pixels its filter reaches with the filter's weight; a pixel's value is the weighted mean
// of the samples around it (Mitsuba's and pbrt-v3's reconstruction). Alongside, each pixel keeps
// the unfiltered first and second moments and the count of the samples that land inside it,
// for the variance and sample-count AOVs. Adding a sample allocates nothing. One film per
// thread; Merge() combines them.
#pragma once

#include "film/pixel_filter.h"
#include "film/splat_film.h"
#include "math/rgb.h"
#include "math/vector.h"
#include "scene/scene_description.h"

#include <string>
#include <vector>

namespace aether::rt {

// What Film::Write puts into the image besides the per-pixel estimates.
struct FilmOutput {
    // Splats added as estimate + splatScale * sum (see SplatFilm); none when null.
    const SplatFilm* splats = nullptr;
    float splatScale = 1;
    // The variance and sample-count AOVs: extra EXR channels variance.R, variance.G,
    // variance.B (32-bit float) and count (32-bit float, exact below 2^24 samples); for the
    // other formats, single-purpose PFM files beside the image, <stem>.variance.pfm (RGB) and
    // <stem>.count.pfm (one channel), since PNG and RGBE would clamp or round them.
    bool aovs = false;
};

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
    // The variance of one sample, m2 - m1^2 per channel, over the samples inside the pixel
    // (what a per-pixel z-test against a reference divides by); 0 without samples.
    Rgb Variance(int x, int y) const;
    long long SampleCount(int x, int y) const;
    long long DroppedSamples() const { return dropped_; }

    // Writes the image atomically; the format follows the extension (.exr, .png, .pfm, .hdr).
    // Splats must not be added while it runs.
    void Write(const std::string& path, const FilmOutput& output = {}) const;

private:
    struct Accumulator {
        double r = 0, g = 0, b = 0, weight = 0;
        // Unfiltered moments of the samples inside the pixel.
        double m1[3] = {0, 0, 0}, m2[3] = {0, 0, 0};
        long long count = 0;
    };

    Accumulator& At(int x, int y);
    const Accumulator& At(int x, int y) const;

    int width_, height_;
    PixelFilter filter_;
    std::vector<Accumulator> pixels_;
    long long dropped_ = 0;
};

} // namespace aether::rt
