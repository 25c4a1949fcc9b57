#include "scene/spectrum.h"

#include <catch2/catch.hpp>

#include <array>

using namespace aether::rt;

TEST_CASE("a constant spectrum of 1 has luminance 1 and the equal-energy white point",
          "[spectrum]") {
    const std::array<float, 2> lambda = {360, 830}, ones = {1, 1};
    const SpectrumToRgbResult r = SpectrumToRgb(lambda, ones, false);
    CHECK(r.rgb.Luminance() == Approx(1.0f).epsilon(0.002));
    // Illuminant E is slightly red in sRGB (whose white is D65).
    CHECK(r.rgb.r == Approx(1.205f).epsilon(0.02));
    CHECK(r.rgb.g == Approx(0.948f).epsilon(0.02));
    CHECK(r.rgb.b == Approx(0.909f).epsilon(0.02));
    CHECK_FALSE(r.clamped);
}

TEST_CASE("spectrum conversion is linear and zero outside the given range", "[spectrum]") {
    const std::array<float, 3> lambda = {400, 550, 700}, v = {0.2f, 0.5f, 0.3f},
                               v2 = {0.4f, 1.0f, 0.6f};
    const Rgb a = SpectrumToRgb(lambda, v, false).rgb, b = SpectrumToRgb(lambda, v2, false).rgb;
    CHECK(b.r == Approx(2 * a.r));
    CHECK(b.g == Approx(2 * a.g));
    CHECK(b.b == Approx(2 * a.b));
    const std::array<float, 2> narrow = {500, 501}, ones = {1, 1};
    CHECK(SpectrumToRgb(narrow, ones, false).rgb.Luminance() < 0.01f);
}

TEST_CASE("long-wavelength reflectance is red, and bounded spectra are clamped", "[spectrum]") {
    const std::array<float, 4> lambda = {400, 580, 600, 700}, red = {0.05f, 0.05f, 0.6f, 0.6f};
    const Rgb c = SpectrumToRgb(lambda, red, true).rgb;
    CHECK(c.r > 4 * c.g);
    CHECK(c.r > 4 * c.b);
    const std::array<float, 2> wide = {360, 830}, bright = {5, 5};
    const SpectrumToRgbResult r = SpectrumToRgb(wide, bright, true);
    CHECK(r.clamped);
    CHECK(r.rgb == Rgb(1));
}
