#include "film/splat_film.h"
#include "render/render_loop.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <sstream>
#include <string>

using namespace aether::rt;

namespace {

// A radiance function that uses the film position and several further dimensions, and
// returns NaN for one in 1000 samples.
Rgb Radiance(Vec2f pFilm, Sampler& sampler) {
    const float u = sampler.Get1D();
    const Vec2f v = sampler.Get2D();
    if (u < 1e-3f) {
        return Rgb(std::numeric_limits<float>::quiet_NaN());
    }
    return {std::sin(pFilm.x * 0.1f) + u, pFilm.y * 0.01f * v.x, v.y};
}

} // namespace

TEST_CASE("renders are the same with 1 and 16 threads", "[render]") {
    for (SamplerType type : {SamplerType::Sobol, SamplerType::Independent}) {
        RenderOptions options;
        options.width = 45; // not a multiple of the tile size
        options.height = 33;
        options.samplesPerPixel = 8;
        options.tileSize = 8;
        options.sampler = type;
        options.seed = 17;
        std::ostringstream log;
        options.threads = 1;
        RenderStats one;
        const Image a = Render(options, Radiance, log, &one);
        options.threads = 16;
        RenderStats sixteen;
        const Image b = Render(options, Radiance, log, &sixteen);
        CHECK(a.pixels == b.pixels);
        CHECK(one.samples == 45u * 33u * 8u);
        CHECK(one.estimator.nonFinite == sixteen.estimator.nonFinite);
        // About one in 1000 samples is NaN: 11880 samples give ~12; none of them reaches the
        // image.
        CHECK(one.estimator.nonFinite > 0);
        for (float p : a.pixels) {
            REQUIRE(std::isfinite(p));
        }
        options.seed = 18;
        CHECK(Render(options, Radiance, log).pixels != a.pixels);
    }
}

TEST_CASE("splatted images are the same with 1 and 16 threads", "[render][film]") {
    // Every sample splats twice at positions drawn from its sampler, so pixels receive splats
    // from many tiles in a scheduling-dependent order. Fixed-point sums make the results equal
    // bit for bit; a float or double atomic sum can differ in the last bits (exact equality
    // is the tolerance, and the check fails for any order-dependent accumulation).
    auto splatted = [](int threads) {
        SplatFilm splats(37, 29, PixelFilter::Gaussian());
        RenderOptions options;
        options.width = 37;
        options.height = 29;
        options.samplesPerPixel = 4;
        options.tileSize = 4;
        options.sampler = SamplerType::Independent;
        options.seed = 5;
        options.threads = threads;
        std::ostringstream log;
        Render(
            options,
            [&](Vec2f pFilm, Sampler& sampler) {
                for (int i = 0; i < 2; ++i) {
                    const Vec2f u = sampler.Get2D();
                    splats.AddSplat({u.x * 37, u.y * 29}, Rgb(u.x, 0.1f / (u.y + 0.01f), 0.3f));
                }
                return Rgb(pFilm.x);
            },
            log);
        std::vector<float> sums;
        for (int y = 0; y < 29; ++y) {
            for (int x = 0; x < 37; ++x) {
                const Rgb s = splats.Sum(x, y);
                sums.insert(sums.end(), {s.r, s.g, s.b});
            }
        }
        return sums;
    };
    const std::vector<float> one = splatted(1);
    CHECK(one == splatted(16));
    CHECK(*std::max_element(one.begin(), one.end()) > 0);
}

TEST_CASE("a render reports itself in one summary line and no progress bar when asked not to",
          "[render]") {
    RenderOptions options;
    options.width = 20;
    options.height = 10;
    options.samplesPerPixel = 2;
    options.threads = 2;
    std::ostringstream log;
    Render(options, Radiance, log);
    const std::string text = log.str();
    CHECK(text.rfind("rendered 20x10, 2 spp, 2 threads in ", 0) == 0);
    CHECK(text.find('\n') == text.size() - 1);
    CHECK(text.find('\r') == std::string::npos);

    options.progress = true;
    std::ostringstream withBar;
    Render(options, Radiance, withBar);
    CHECK(withBar.str().find("100%") != std::string::npos);
}

TEST_CASE("a cancelled render stops, keeping the mean of the samples each pixel got", "[render]") {
    RenderOptions options;
    options.width = 8;
    options.height = 8;
    options.samplesPerPixel = 4;
    options.tileSize = 4;
    options.threads = 1;
    std::atomic<bool> cancel{false};
    options.cancel = &cancel;
    int calls = 0;
    std::ostringstream log;
    RenderStats stats;
    // Cancelled in the middle of the 26th pixel: 25 pixels have all their samples, one has
    // two of four, the rest none.
    const Image image = Render(
        options,
        [&](int x, int y, Vec2f, Sampler&) {
            cancel = ++calls == 102;
            return Rgb(1, static_cast<float>(x), static_cast<float>(y));
        },
        log, &stats);
    CHECK(stats.cancelled);
    CHECK(stats.samples == 102);
    int lit = 0;
    for (int y = 0; y < 8; ++y) {
        for (int x = 0; x < 8; ++x) {
            const float* p = &image.pixels[(static_cast<size_t>(y) * 8 + x) * 3];
            if (p[0] == 0) {
                CHECK((p[1] == 0 && p[2] == 0));
                continue;
            }
            ++lit;
            CHECK(p[0] == 1);
            CHECK(p[1] == static_cast<float>(x));
            CHECK(p[2] == static_cast<float>(y));
        }
    }
    CHECK(lit == 26);
    CHECK(log.str().rfind("cancelled 8x8, 4 spp, 1 threads after ", 0) == 0);
}
