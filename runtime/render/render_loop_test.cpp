#include "render/render_loop.h"

#include <catch2/catch.hpp>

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
