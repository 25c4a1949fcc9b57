#include "film/record_film.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace aether::rt {

RecordFilm::RecordFilm(int width, int height) : width_(width), height_(height) {
    if (width <= 0 || height <= 0) {
        throw std::invalid_argument("film dimensions must be positive");
    }
    const size_t n = static_cast<size_t>(width) * static_cast<size_t>(height) * 3;
    sums_ = std::make_unique<std::atomic<int64_t>[]>(n);
    squares_ = std::make_unique<std::atomic<double>[]>(n);
    for (size_t i = 0; i < n; ++i) {
        sums_[i].store(0, std::memory_order_relaxed);
        squares_[i].store(0, std::memory_order_relaxed);
    }
}

void RecordFilm::AddSample(int x, int y, const Rgb& total) {
    const bool inRange = std::abs(total.r) <= kMaxValue && std::abs(total.g) <= kMaxValue
                         && std::abs(total.b) <= kMaxValue; // false for NaN as well
    if (!inRange || x < 0 || y < 0 || x >= width_ || y >= height_) {
        Drop();
        return;
    }
    const size_t i =
        (static_cast<size_t>(y) * static_cast<size_t>(width_) + static_cast<size_t>(x)) * 3;
    const double unit = std::ldexp(1.0, kFractionBits);
    for (size_t c = 0; c < 3; ++c) {
        sums_[i + c].fetch_add(static_cast<int64_t>(std::llround(double(total[c]) * unit)),
                               std::memory_order_relaxed);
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
    const double unit = std::ldexp(1.0, -kFractionBits);
    const size_t count = static_cast<size_t>(width_) * static_cast<size_t>(height_) * 3;
    for (size_t i = 0; i < count; ++i) {
        const double mean =
            static_cast<double>(sums_[i].load(std::memory_order_relaxed)) * unit / n;
        image.pixels[i] += static_cast<float>(mean);
        if (standardError && n > 1) {
            const double squares = squares_[i].load(std::memory_order_relaxed) / n;
            const double variance = std::max(0.0, squares - mean * mean) / (n - 1);
            const double own = standardError->pixels[i];
            standardError->pixels[i] = static_cast<float>(std::sqrt(own * own + variance));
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
