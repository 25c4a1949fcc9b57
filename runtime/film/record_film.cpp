#include "film/record_film.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace aether::rt {

RecordFilm::RecordFilm(int width, int height)
    : width_(width), height_(height), sums_(width, height, PixelFilter::Box(0.5f)) {
    const size_t n = static_cast<size_t>(width) * static_cast<size_t>(height) * 3;
    squares_ = std::make_unique<std::atomic<double>[]>(n);
    for (size_t i = 0; i < n; ++i) {
        squares_[i].store(0, std::memory_order_relaxed);
    }
}

void RecordFilm::AddSample(int x, int y, const Rgb& total) {
    if (x < 0 || y < 0 || x >= width_ || y >= height_) {
        Drop();
        return;
    }
    // At the pixel's centre the one-pixel box reaches that pixel alone, with weight 1. A total
    // the splat film drops (too large, not finite) has its square dropped with it.
    const long long dropped = sums_.DroppedSplats();
    sums_.AddSplat({static_cast<float>(x) + 0.5f, static_cast<float>(y) + 0.5f}, total);
    if (sums_.DroppedSplats() != dropped) {
        return;
    }
    const size_t i =
        (static_cast<size_t>(y) * static_cast<size_t>(width_) + static_cast<size_t>(x)) * 3;
    for (size_t c = 0; c < 3; ++c) {
        const double square = double(total[c]) * double(total[c]);
        double old = squares_[i + c].load(std::memory_order_relaxed);
        while (
            !squares_[i + c].compare_exchange_weak(old, old + square, std::memory_order_relaxed)) {
        }
    }
}

void RecordFilm::AddTo(Image& image, Image* standardError, int samplesPerPixel) const {
    if (image.width != width_ || image.height != height_ || image.channels != 3
        || (standardError
            && (standardError->width != width_ || standardError->height != height_
                || standardError->channels != 3))) {
        throw std::invalid_argument("records need RGB images of the film's size");
    }
    const double n = std::max(1, samplesPerPixel);
    for (int y = 0; y < height_; ++y) {
        for (int x = 0; x < width_; ++x) {
            const Rgb sum = sums_.Sum(x, y);
            const size_t pixel =
                static_cast<size_t>(y) * static_cast<size_t>(width_) + static_cast<size_t>(x);
            for (size_t c = 0; c < 3; ++c) {
                const size_t i = pixel * 3 + c;
                const double mean = static_cast<double>(sum[c]) / n;
                image.pixels[i] += static_cast<float>(mean);
                if (standardError && n > 1) {
                    const double squares = squares_[i].load(std::memory_order_relaxed) / n;
                    const double variance = std::max(0.0, squares - mean * mean) / (n - 1);
                    const double own = standardError->pixels[i];
                    standardError->pixels[i] = static_cast<float>(std::sqrt(own * own + variance));
                }
            }
        }
    }
}

void SampleRecords::Record(Vec2f p, const Rgb& value) {
    if (!film_) {
        return;
    }
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(value.r)
        || !std::isfinite(value.g) || !std::isfinite(value.b) || p.x < 0 || p.y < 0
        || p.x >= static_cast<float>(film_->Width())
        || p.y >= static_cast<float>(film_->Height())) {
        film_->Drop();
        return;
    }
    if (value.IsBlack()) {
        return; // most of a path tracer's candidates
    }
    const int x = static_cast<int>(p.x), y = static_cast<int>(p.y);
    for (int i = 0; i < count_; ++i) {
        Entry& e = entries_[static_cast<size_t>(i)];
        if (e.x == x && e.y == y) {
            e.total += value;
            return;
        }
    }
    if (count_ == kEntries) {
        Flush();
    }
    entries_[static_cast<size_t>(count_++)] = {x, y, value};
}

void SampleRecords::Flush() {
    for (int i = 0; i < count_; ++i) {
        const Entry& e = entries_[static_cast<size_t>(i)];
        film_->AddSample(e.x, e.y, e.total);
    }
    count_ = 0;
}

} // namespace aether::rt
