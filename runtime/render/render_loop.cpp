#include "render/render_loop.h"

#include "render/progress_bar.h"

#include <tbb/blocked_range2d.h>
#include <tbb/combinable.h>
#include <tbb/global_control.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ostream>
#include <string>

namespace aether::rt {

namespace {

Sampler MakeSampler(const RenderOptions& options) {
    if (options.sampler == SamplerType::Independent) {
        return Sampler(IndependentSampler(options.seed));
    }
    return Sampler(SobolSampler(options.seed));
}

} // namespace

bool RenderOptions::ProgressDefault() {
    return isatty(fileno(stderr)) != 0;
}

Image Render(const RenderOptions& options, const PixelRadianceFunction& radiance, std::ostream& log,
             RenderStats* stats) {
    const int w = options.width, h = options.height, tile = options.tileSize;
    Image image{w, h, 3, std::vector<float>(static_cast<std::size_t>(w) * h * 3)};
    if (options.standardError) {
        *options.standardError = image;
    }
    const int tilesX = (w + tile - 1) / tile, tilesY = (h + tile - 1) / tile;
    const uint64_t all = static_cast<uint64_t>(w) * static_cast<uint64_t>(h)
                         * static_cast<uint64_t>(options.samplesPerPixel);
    ProgressBar progress(log, options.progress, all);
    tbb::combinable<EstimatorStats> perThread;
    const auto cancelled = [&] {
        return (options.cancel && options.cancel->load(std::memory_order_relaxed))
               || (options.failed && options.failed->load(std::memory_order_relaxed));
    };

    const int threads =
        options.threads > 0 ? options.threads : tbb::this_task_arena::max_concurrency();
    // The arena alone cannot exceed the process's default worker limit (cores - 1); the
    // control raises it while this render runs, so a requested thread count is honoured.
    const tbb::global_control workers(tbb::global_control::max_allowed_parallelism,
                                      static_cast<std::size_t>(threads));
    tbb::task_arena arena(threads);
    const auto start = std::chrono::steady_clock::now();
    arena.execute([&] {
        tbb::parallel_for(
            tbb::blocked_range2d<int>(0, tilesY, 1, 0, tilesX, 1),
            [&](const tbb::blocked_range2d<int>& range) {
                Sampler sampler = MakeSampler(options);
                EstimatorStats& counts = perThread.local();
                for (int ty = range.rows().begin(); ty != range.rows().end(); ++ty) {
                    for (int tx = range.cols().begin(); tx != range.cols().end(); ++tx) {
                        if (cancelled()) {
                            return;
                        }
                        uint64_t tileSamples = 0;
                        for (int y = ty * tile; y < Min(h, (ty + 1) * tile); ++y) {
                            for (int x = tx * tile; x < Min(w, (tx + 1) * tile); ++x) {
                                Rgb sum(0);
                                // Second moments in double: a float sum of squares loses the
                                // variance of a bright pixel to cancellation.
                                double squares[3] = {0, 0, 0};
                                int taken = 0;
                                for (; taken < options.samplesPerPixel && !cancelled(); ++taken) {
                                    sampler.StartPixelSample(x, y, static_cast<uint32_t>(taken));
                                    const Vec2f jitter = sampler.Get2D();
                                    const Vec2f pFilm{static_cast<float>(x) + jitter.x,
                                                      static_cast<float>(y) + jitter.y};
                                    // The radiance function returns an estimate already;
                                    // Estimate with p = 1 only drops non-finite ones.
                                    const Rgb value =
                                        Estimate(radiance(x, y, pFilm, sampler), 1, counts);
                                    sum += value;
                                    for (int c = 0; c < 3; ++c) {
                                        squares[c] += static_cast<double>(value[c]) * value[c];
                                    }
                                }
                                tileSamples += static_cast<uint64_t>(taken);
                                float* p = &image.pixels[(static_cast<std::size_t>(y) * w + x) * 3];
                                const Rgb mean = taken > 0 ? sum / static_cast<float>(taken) : sum;
                                p[0] = mean.r;
                                p[1] = mean.g;
                                p[2] = mean.b;
                                if (options.standardError && taken > 1) {
                                    float* e =
                                        &options.standardError
                                             ->pixels[(static_cast<std::size_t>(y) * w + x) * 3];
                                    const double n = taken;
                                    for (int c = 0; c < 3; ++c) {
                                        const double m = static_cast<double>(sum[c]) / n;
                                        const double variance =
                                            std::max(0.0, (squares[c] - n * m * m) / (n - 1));
                                        e[c] = static_cast<float>(std::sqrt(variance / n));
                                    }
                                }
                            }
                        }
                        progress.Advance(tileSamples);
                    }
                }
            },
            tbb::simple_partitioner());
    });
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

    RenderStats result;
    result.seconds = seconds;
    result.threads = threads;
    perThread.combine_each([&](const EstimatorStats& s) { result.estimator += s; });
    result.samples = result.estimator.samples;
    result.cancelled = result.samples < all;
    progress.Finish();
    char line[320];
    const double rate = seconds > 0 ? static_cast<double>(result.samples) / seconds * 1e-6 : 0.0;
    const auto nonFinite = static_cast<unsigned long long>(result.estimator.nonFinite);
    const bool failed = options.failed && options.failed->load(std::memory_order_relaxed);
    if (result.cancelled) {
        std::snprintf(line, sizeof line,
                      "%s %dx%d, %d spp, %d threads after %.3f s with %.1f%% of the "
                      "samples (%.2f M samples/s, %llu non-finite dropped)\n",
                      failed ? "stopped by the integrator's error:" : "cancelled", w, h,
                      options.samplesPerPixel, threads, seconds,
                      all > 0 ? 100.0 * static_cast<double>(result.samples) / all : 0.0, rate,
                      nonFinite);
    } else {
        std::snprintf(line, sizeof line,
                      "rendered %dx%d, %d spp, %d threads in %.3f s (%.2f M samples/s, %llu "
                      "non-finite dropped)\n",
                      w, h, options.samplesPerPixel, threads, seconds, rate, nonFinite);
    }
    log << line;
    if (stats) {
        *stats = result;
    }
    return image;
}

Image Render(const RenderOptions& options, const RadianceFunction& radiance, std::ostream& log,
             RenderStats* stats) {
    return Render(
        options, [&](int, int, Vec2f pFilm, Sampler& sampler) { return radiance(pFilm, sampler); },
        log, stats);
}

} // namespace aether::rt
