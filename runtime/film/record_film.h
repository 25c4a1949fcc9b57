// What an integrator's film.record(pixel, value) contributes: per pixel, the sum over the render
// of each sample's total recorded there, and the sum of the totals' squares, from which the
// pixel's standard error follows as it does for the estimates the render loop averages. Sums
// are fixed point (as SplatFilm's), so the image does not depend on the order in which threads
// record; the squares are doubles (only the standard-error image can change in its last bits).
// A record lands in the pixel its position lies in: the render loop's pixels are means of the
// samples inside them, a box one pixel wide, and these are their twins. The sums are a
// SplatFilm's with that box (one pixel each).
#pragma once

#include "film/image_io.h"
#include "film/splat_film.h"
#include "math/rgb.h"
#include "math/vector.h"

#include <array>
#include <atomic>
#include <cstdint>
#include <memory>

namespace aether::rt {

class RecordFilm {
public:
    RecordFilm(int width, int height);

    int Width() const { return width_; }
    int Height() const { return height_; }

    // One sample's total at pixel (x, y), inside the film. Thread-safe and lock-free.
    void AddSample(int x, int y, const Rgb& total);
    long long Dropped() const {
        return dropped_.load(std::memory_order_relaxed) + sums_.DroppedSplats();
    }
    void Drop() { dropped_.fetch_add(1, std::memory_order_relaxed); }

    // Adds sum / spp to every pixel of `image` and, where `standardError` is given, combines
    // the records' standard error, sqrt((squares / spp - mean^2) / (spp - 1)), with the
    // pixel's own in quadrature. Call once recording has finished.
    void AddTo(Image& image, Image* standardError, int samplesPerPixel) const;

private:
    int width_, height_;
    SplatFilm sums_;
    std::unique_ptr<std::atomic<double>[]> squares_; // RGB interleaved, row by row from the top
    std::atomic<long long> dropped_{0};
};

// One sample's records, summed per pixel before they reach the film (so that the film's squares
// are of the sample's totals), flushed when the sample ends. Holds a few pixels; a sample that
// records into more flushes early.
class SampleRecords {
public:
    explicit SampleRecords(RecordFilm* film) : film_(film) {}
    SampleRecords(const SampleRecords&) = delete;
    SampleRecords& operator=(const SampleRecords&) = delete;
    ~SampleRecords() { Flush(); }

    // film.record(p, value), p in pixels from the top-left corner; a position outside the film
    // or a value that is not finite is dropped (and counted).
    void Record(Vec2f p, const Rgb& value);
    void Flush();

private:
    struct Entry {
        int x, y;
        Rgb total;
    };
    static constexpr int kEntries = 8;

    RecordFilm* film_;
    std::array<Entry, kEntries> entries_;
    int count_ = 0;
};

} // namespace aether::rt
