#include "film/splat_film.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace aether::rt {

SplatFilm::SplatFilm(int width, int height, PixelFilter filter)
    : width_(width), height_(height), filter_(filter) {
    if (width <= 0 || height <= 0) {
        throw std::invalid_argument("film dimensions must be positive");
    }
    const size_t n = static_cast<size_t>(width) * static_cast<size_t>(height) * 3;
    sums_ = std::make_unique<std::atomic<int64_t>[]>(n);
    for (size_t i = 0; i < n; ++i) {
        sums_[i].store(0, std::memory_order_relaxed);
    }
}

void SplatFilm::AddSplat(Vec2f pFilm, Rgb radiance) {
    const bool inRange = std::abs(radiance.r) <= kMaxSplat && std::abs(radiance.g) <= kMaxSplat
                         && std::abs(radiance.b) <= kMaxSplat; // false for NaN as well
    if (!inRange || !std::isfinite(pFilm.x) || !std::isfinite(pFilm.y)) {
        dropped_.fetch_add(1, std::memory_order_relaxed);
        return;
    }
    const float radius = filter_.Radius();
    const int x0 = std::max(0, static_cast<int>(std::ceil(pFilm.x - 0.5f - radius)));
    const int x1 = std::min(width_ - 1, static_cast<int>(std::floor(pFilm.x - 0.5f + radius)));
    const int y0 = std::max(0, static_cast<int>(std::ceil(pFilm.y - 0.5f - radius)));
    const int y1 = std::min(height_ - 1, static_cast<int>(std::floor(pFilm.y - 0.5f + radius)));
    const double unit = std::ldexp(1.0, kFractionBits);
    for (int y = y0; y <= y1; ++y) {
        const float wy = filter_.Evaluate1D(static_cast<float>(y) + 0.5f - pFilm.y);
        for (int x = x0; x <= x1; ++x) {
            const float w = wy * filter_.Evaluate1D(static_cast<float>(x) + 0.5f - pFilm.x);
            if (w == 0) {
                continue;
            }
            std::atomic<int64_t>* p = &sums_[(static_cast<size_t>(y) * static_cast<size_t>(width_)
                                              + static_cast<size_t>(x))
                                             * 3];
            for (int c = 0; c < 3; ++c) {
                const auto fixed =
                    static_cast<int64_t>(std::llround(double(w) * radiance[c] * unit));
                p[c].fetch_add(fixed, std::memory_order_relaxed);
            }
        }
    }
}

Rgb SplatFilm::Sum(int x, int y) const {
    if (x < 0 || y < 0 || x >= width_ || y >= height_) {
        throw std::out_of_range("splat pixel outside the film");
    }
    const std::atomic<int64_t>* p =
        &sums_[(static_cast<size_t>(y) * static_cast<size_t>(width_) + static_cast<size_t>(x)) * 3];
    const double unit = std::ldexp(1.0, -kFractionBits);
    return {static_cast<float>(static_cast<double>(p[0].load(std::memory_order_relaxed)) * unit),
            static_cast<float>(static_cast<double>(p[1].load(std::memory_order_relaxed)) * unit),
            static_cast<float>(static_cast<double>(p[2].load(std::memory_order_relaxed)) * unit)};
}

void SplatFilm::AddTo(Image& image, float scale) const {
    if (image.width != width_ || image.height != height_ || image.channels != 3) {
        throw std::invalid_argument("splats need an RGB image of the film's size");
    }
    for (int y = 0; y < height_; ++y) {
        for (int x = 0; x < width_; ++x) {
            const Rgb s = scale * Sum(x, y);
            float* p = &image.pixels[(static_cast<size_t>(y) * static_cast<size_t>(width_)
                                      + static_cast<size_t>(x))
                                     * 3];
            p[0] += s.r;
            p[1] += s.g;
            p[2] += s.b;
        }
    }
}

} // namespace aether::rt
