// Contributions to pixels other than the one being rendered (light tracing, BDPT's t = 1
// strategies), splatted through the pixel filter from any thread at once. They are kept apart
// from the film's weighted per-pixel estimates because they are not normalized by filter
// weight: at output a pixel is estimate + scale * splat sum (pbrt-v4's RGBFilm::AddSplat), with
// scale = 1 / (samples per pixel) for a light tracer.
#pragma once

#include "film/image_io.h"
#include "film/pixel_filter.h"
#include "math/rgb.h"
#include "math/vector.h"

#include <atomic>
#include <cstdint>
#include <memory>

namespace aether::rt {

class SplatFilm {
public:
    SplatFilm(int width, int height, PixelFilter filter);

    int Width() const { return width_; }
    int Height() const { return height_; }

    // `pFilm` in pixels, origin top-left (as Film::AddSample). Thread-safe and lock-free;
    // non-finite or out-of-range contributions are dropped and counted. Allocates nothing.
    void AddSplat(Vec2f pFilm, Rgb radiance);

    // The splatted sum at a pixel; call once splatting has finished.
    Rgb Sum(int x, int y) const;
    // Adds scale * Sum to every pixel of an RGB image of the film's size (a render's image:
    // estimate + scale * splats, as Film::Write does).
    void AddTo(Image& image, float scale) const;
    long long DroppedSplats() const { return dropped_.load(std::memory_order_relaxed); }

private:
    // Sums are kept in fixed point, 2^-kFractionBits units in 64-bit integers: integer addition
    // is associative, so the image is bit for bit the same whatever the order threads splat in
    // (an atomic float or double sum is not; per-thread films merged in a fixed order would
    // not be either, since which thread traces which path depends on scheduling). The unit,
    // 2^-24 ~ 6e-8, is a float ulp at 1, so splats of order 1 keep float precision and
    // smaller ones lose only what they barely contribute; a pixel holds sums up to 2^39 ~ 5e11,
    // and one splat is limited to kMaxSplat = 2^16 so that 2^23 of them still fit.
    static constexpr int kFractionBits = 24;
    static constexpr double kMaxSplat = 65536.0;

    int width_, height_;
    PixelFilter filter_;
    std::unique_ptr<std::atomic<int64_t>[]> sums_; // RGB interleaved, row by row from the top
    std::atomic<long long> dropped_{0};
};

} // namespace aether::rt
