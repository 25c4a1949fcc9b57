#include "film/film.h"

#include "film/image_io.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <stdexcept>

namespace aether::rt {

namespace fs = std::filesystem;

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
            Accumulator& a = At(x, y);
            a.r += double(w) * radiance.r;
            a.g += double(w) * radiance.g;
            a.b += double(w) * radiance.b;
            a.weight += w;
        }
    }
    const int px = static_cast<int>(std::floor(pFilm.x)),
              py = static_cast<int>(std::floor(pFilm.y));
    if (px >= 0 && py >= 0 && px < width_ && py < height_) {
        Accumulator& a = At(px, py);
        for (int c = 0; c < 3; ++c) {
            a.m1[c] += radiance[c];
            a.m2[c] += double(radiance[c]) * radiance[c];
        }
        ++a.count;
    }
}

// Unchecked: AddSample clamps its pixel range. The const lookup serves the public accessors
// and checks.
Film::Accumulator& Film::At(int x, int y) {
    return pixels_[static_cast<size_t>(y) * static_cast<size_t>(width_) + static_cast<size_t>(x)];
}

const Film::Accumulator& Film::At(int x, int y) const {
    return pixels_.at(static_cast<size_t>(y) * static_cast<size_t>(width_)
                      + static_cast<size_t>(x));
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
        for (int c = 0; c < 3; ++c) {
            pixels_[i].m1[c] += other.pixels_[i].m1[c];
            pixels_[i].m2[c] += other.pixels_[i].m2[c];
        }
        pixels_[i].count += other.pixels_[i].count;
    }
    dropped_ += other.dropped_;
}

Rgb Film::Pixel(int x, int y) const {
    const Accumulator& a = At(x, y);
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

Rgb Film::Variance(int x, int y) const {
    const Accumulator& a = At(x, y);
    if (a.count == 0) {
        return Rgb(0);
    }
    const double n = static_cast<double>(a.count);
    Rgb v;
    for (int c = 0; c < 3; ++c) {
        const double mean = a.m1[c] / n;
        // Rounding can leave m2 - m1^2 slightly negative for constant samples.
        v[c] = static_cast<float>(std::max(0.0, a.m2[c] / n - mean * mean));
    }
    return v;
}

long long Film::SampleCount(int x, int y) const {
    return At(x, y).count;
}

void Film::Write(const std::string& path, const FilmOutput& output) const {
    if (output.splats && (output.splats->Width() != width_ || output.splats->Height() != height_)) {
        throw std::invalid_argument("the splat film's size differs from the film's");
    }
    std::string ext = fs::path(path).extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    const bool exr = ext == ".exr";
    const bool channels = output.aovs && exr;
    Image image{width_, height_, channels ? 7 : 3, {}};
    image.pixels.reserve(pixels_.size() * static_cast<size_t>(image.channels));
    Image variance{width_, height_, 3, {}}, count{width_, height_, 1, {}};
    for (int y = 0; y < height_; ++y) {
        for (int x = 0; x < width_; ++x) {
            Rgb c = Pixel(x, y);
            if (output.splats) {
                c += output.splatScale * output.splats->Sum(x, y);
            }
            image.pixels.insert(image.pixels.end(), {c.r, c.g, c.b});
            if (!output.aovs) {
                continue;
            }
            const Rgb v = Variance(x, y);
            const auto n = static_cast<float>(SampleCount(x, y));
            Image& vTarget = channels ? image : variance;
            vTarget.pixels.insert(vTarget.pixels.end(), {v.r, v.g, v.b});
            (channels ? image : count).pixels.push_back(n);
        }
    }
    static const std::string kAovChannels[] = {"R",          "G",          "B",    "variance.R",
                                               "variance.G", "variance.B", "count"};
    WriteImage(path, image,
               channels ? std::span<const std::string>(kAovChannels)
                        : std::span<const std::string>());
    if (output.aovs && !exr) {
        const fs::path p(path);
        WriteImage((p.parent_path() / (p.stem().string() + ".variance.pfm")).string(), variance);
        WriteImage((p.parent_path() / (p.stem().string() + ".count.pfm")).string(), count);
    }
}

} // namespace aether::rt
