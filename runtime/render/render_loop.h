// The parallel render loop: the image split into square tiles rendered by oneTBB, every pixel
// sample drawn from a Sampler addressed by (pixel, sample index), so the image is bit for bit
// the same with 1 or 16 threads. Each pixel is the mean of its samples (a box filter confined
// to the pixel: filters reaching into neighbours would make the sum order thread-dependent).
#pragma once

#include "estimator/estimator.h"
#include "film/image_io.h"
#include "math/rgb.h"
#include "math/vector.h"
#include "sampler/sampler.h"

#include <atomic>
#include <cstdint>
#include <functional>
#include <iosfwd>

namespace aether::rt {

enum class SamplerType { Independent, Sobol };

struct RenderOptions {
    int width = 0, height = 0;
    int samplesPerPixel = 1;
    int threads = 0; // 0: all hardware threads
    int tileSize = 16;
    SamplerType sampler = SamplerType::Sobol;
    uint64_t seed = 0;
    // A progress bar on the log stream; RenderOptions::ProgressDefault() draws it only when
    // stderr is a terminal, so logs and CI output stay clean.
    bool progress = false;
    static bool ProgressDefault();
    // When set (by a signal handler, say) the render stops: every pixel after the sample in
    // progress, tiles not started at once. The image then holds the mean of the samples each
    // pixel got, black where it got none.
    const std::atomic<bool>* cancel = nullptr;
    // Set when the radiance function failed: the render stops as it does when cancelled.
    const std::atomic<bool>* failed = nullptr;
    // When set, receives each pixel's standard error per channel: the samples' standard
    // deviation over the square root of their count (0 with fewer than two samples).
    Image* standardError = nullptr;
};

struct RenderStats {
    double seconds = 0;
    uint64_t samples = 0;
    int threads = 0;
    EstimatorStats estimator; // samples dropped as non-finite
    bool cancelled = false;   // stopped by RenderOptions::cancel before every sample was taken
};

// Radiance arriving through film position pFilm (pixels, origin top-left), drawing further
// uniforms from the sampler. Called concurrently; it must not allocate.
using RadianceFunction = std::function<Rgb(Vec2f pFilm, Sampler& sampler)>;
// The same for a film position inside pixel (x, y), given as well: compiled integrators take
// it, and it cannot be recovered from pFilm (x + a jitter just below 1 rounds up to x + 1).
using PixelRadianceFunction = std::function<Rgb(int x, int y, Vec2f pFilm, Sampler& sampler)>;

// Renders the image (RGB, row by row from the top) and writes the one-line summary to `log`.
Image Render(const RenderOptions& options, const PixelRadianceFunction& radiance, std::ostream& log,
             RenderStats* stats = nullptr);
Image Render(const RenderOptions& options, const RadianceFunction& radiance, std::ostream& log,
             RenderStats* stats = nullptr);

} // namespace aether::rt
