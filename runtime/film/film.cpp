#include "film/film.h"

#include "film/image_io.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace aether::rt {

Film::Film(int width, int height, PixelFilter filter)
    : width_(width), height_(height), filter_(filter) {
    if (width <= 0 || height <= 0) {
        throw std::invalid_argument("film dimensions must be positive");
    }
    pixels_.resize(static_cast<size_t>(width) * static_cast<size_t>(height));
}

Film::Film(const FilmDesc& desc)
    : Film(desc.width, desc.height,
           desc.filter == FilmDesc::Filter::Box ? PixelFilter::Box(desc.filterRadius)
                                                : PixelFilter::Gaussian(desc.filterStddev)) {}

void Film::AddSample(Vec2f pFilm, Rgb radiance) {
    if (!std::isfinite(radiance.r) || !std::isfinite(radiance.g) || !std::isfinite(radiance.b)
        || !std::isfinite(pFilm.x) || !std::isfinite(pFilm.y)) {
        ++dropped_;
        return;
    }
    const float radius = filter_.Radius();
    // Pixels whose centres lie within the radius of the sample.
    const int x0 = std::max(0, static_cast<int>(std::ceil(pFilm.x - 0.5f - radius)));
    const int x1 = std::min(width_ - 1, static_cast<int>(std::floor(pFilm.x - 0.5f + radius)));
    const int y0 = std::max(0, static_cast<int>(std::ceil(pFilm.y - 0.5f - radius)));
    const int y1 = std::min(height_ - 1, static_cast<int>(std::floor(pFilm.y - 0.5f + radius)));
    for (int y = y0; y <= y1; ++y) {
        const float wy = filter_.Evaluate1D(static_cast<float>(y) + 0.5f - pFilm.y);
        for (int x = x0; x <= x1; ++x) {
            const float w = wy * filter_.Evaluate1D(static_cast<float>(x) + 0.5f - pFilm.x);
            if (w == 0) {
                continue;
            }
            Accumulator& a = pixels_[static_cast<size_t>(y) * static_cast<size_t>(width_)
                                     + static_cast<size_t>(x)];
            a.r += double(w) * radiance.r;
            a.g += double(w) * radiance.g;
            a.b += double(w) * radiance.b;
            a.weight += w;
        }
    }
}

void Film::Merge(const Film& other) {
    if (other.width_ != width_ || other.height_ != height_) {
        throw std::invalid_argument("cannot merge films of different sizes");
    }
    for (size_t i = 0; i < pixels_.size(); ++i) {
        pixels_[i].r += other.pixels_[i].r;
        pixels_[i].g += other.pixels_[i].g;
        pixels_[i].b += other.pixels_[i].b;
        pixels_[i].weight += other.pixels_[i].weight;
    }
    dropped_ += other.dropped_;
}

Rgb Film::Pixel(int x, int y) const {
    const Accumulator& a =
        pixels_.at(static_cast<size_t>(y) * static_cast<size_t>(width_) + static_cast<size_t>(x));
    if (a.weight <= 0) {
        return Rgb(0);
    }
    return {static_cast<float>(a.r / a.weight), static_cast<float>(a.g / a.weight),
            static_cast<float>(a.b / a.weight)};
}

std::vector<float> Film::Pixels() const {
    std::vector<float> out;
    out.reserve(pixels_.size() * 3);
    for (int y = 0; y < height_; ++y) {
        for (int x = 0; x < width_; ++x) {
            const Rgb c = Pixel(x, y);
            out.insert(out.end(), {c.r, c.g, c.b});
        }
    }
    return out;
}

void Film::Write(const std::string& path) const {
    WriteImage(path, {width_, height_, 3, Pixels()});
}

} // namespace aether::rt
