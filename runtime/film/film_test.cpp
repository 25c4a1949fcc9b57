#include "film/film.h"
#include "film/image_io.h"
#include "scene/scene_error.h"

#include <catch2/catch.hpp>

#include <filesystem>
#include <limits>

using namespace aether::rt;
namespace fs = std::filesystem;

namespace {

// A fresh, empty directory for one test's output.
fs::path OutputDir(const std::string& name) {
    const fs::path dir = fs::temp_directory_path() / ("aether_film_test_" + name);
    fs::remove_all(dir);
    fs::create_directories(dir);
    return dir;
}

size_t FileCount(const fs::path& dir) {
    size_t n = 0;
    for ([[maybe_unused]] const auto& entry : fs::directory_iterator(dir)) {
        ++n;
    }
    return n;
}

} // namespace

TEST_CASE("the box filter keeps a sample in its own pixel", "[film]") {
    Film film(4, 3, PixelFilter::Box());
    film.AddSample({1.5f, 2.5f}, Rgb(1, 2, 3));
    film.AddSample({1.2f, 2.8f}, Rgb(3, 2, 1));
    CHECK(film.Pixel(1, 2) == Rgb(2, 2, 2));
    CHECK(film.Pixel(0, 2) == Rgb(0));
    CHECK(film.Pixel(2, 2) == Rgb(0));
    CHECK(film.Pixel(1, 1) == Rgb(0));
}

TEST_CASE("Mitsuba's Gaussian filter spreads samples and keeps constants constant", "[film]") {
    const PixelFilter gaussian = PixelFilter::Gaussian();
    CHECK(gaussian.Radius() == Approx(2.0f));
    CHECK(gaussian.Evaluate1D(2.0f) == Approx(0.0f).margin(1e-7));
    CHECK(gaussian.Evaluate1D(0.5f) < gaussian.Evaluate1D(0.0f));
    Film film(5, 5, gaussian);
    film.AddSample({2.5f, 2.5f}, Rgb(1));
    CHECK(film.Pixel(3, 2) == Rgb(1)); // the neighbour's only sample
    Film constant(8, 6, gaussian);
    for (int i = 0; i < 16 * 12; ++i) {
        constant.AddSample(
            {(static_cast<float>(i % 16) + 0.3f) / 2, (static_cast<float>(i / 16) + 0.6f) / 2},
            Rgb(0.7f));
    }
    for (int y = 0; y < 6; ++y) {
        for (int x = 0; x < 8; ++x) {
            CHECK(constant.Pixel(x, y).g == Approx(0.7f));
        }
    }
}

TEST_CASE("a film follows its scene description", "[film]") {
    FilmDesc desc;
    desc.width = 7;
    desc.height = 5;
    desc.filter = FilmDesc::Filter::Box;
    desc.filterRadius = 1.0f;
    Film film(desc);
    CHECK(film.Width() == 7);
    CHECK(film.Height() == 5);
    film.AddSample({3.5f, 2.5f}, Rgb(1));
    CHECK(film.Pixel(4, 2) == Rgb(1)); // reached by the wider box
    CHECK(film.Pixel(5, 2) == Rgb(0));
}

TEST_CASE("non-finite samples are dropped and counted", "[film]") {
    Film film(2, 2, PixelFilter::Box());
    film.AddSample({0.5f, 0.5f}, Rgb(1));
    film.AddSample({0.5f, 0.5f}, Rgb(std::numeric_limits<float>::quiet_NaN()));
    film.AddSample({0.5f, 0.5f}, Rgb(std::numeric_limits<float>::infinity(), 0, 0));
    CHECK(film.Pixel(0, 0) == Rgb(1));
    CHECK(film.DroppedSamples() == 2);
}

TEST_CASE("merging films equals adding every sample to one", "[film]") {
    Film a(3, 3, PixelFilter::Gaussian()), b(3, 3, PixelFilter::Gaussian()),
        both(3, 3, PixelFilter::Gaussian());
    a.AddSample({0.7f, 1.1f}, Rgb(1, 0, 0));
    b.AddSample({2.2f, 1.9f}, Rgb(0, 1, 0));
    both.AddSample({0.7f, 1.1f}, Rgb(1, 0, 0));
    both.AddSample({2.2f, 1.9f}, Rgb(0, 1, 0));
    a.Merge(b);
    for (int i = 0; i < 9; ++i) {
        CHECK(a.Pixel(i % 3, i / 3).r == Approx(both.Pixel(i % 3, i / 3).r));
        CHECK(a.Pixel(i % 3, i / 3).g == Approx(both.Pixel(i % 3, i / 3).g));
    }
}

TEST_CASE("images round-trip through every output format", "[film]") {
    const fs::path dir = OutputDir("formats");
    Film film(3, 2, PixelFilter::Box());
    const Rgb values[6] = {{0.1f, 0.2f, 0.3f}, {0.5f, 0.25f, 0.125f}, {1, 0, 0}, {0, 1, 0},
                           {0, 0, 1},          {0.9f, 0.8f, 0.7f}};
    for (int i = 0; i < 6; ++i) {
        film.AddSample({static_cast<float>(i % 3) + 0.5f, static_cast<float>(i / 3) + 0.5f},
                       values[i]);
    }
    for (const char* ext : {".exr", ".pfm", ".hdr", ".png"}) {
        const std::string path = (dir / (std::string("image") + ext)).string();
        film.Write(path);
        const Image image = ReadImage(path);
        REQUIRE(image.width == 3);
        REQUIRE(image.height == 2);
        REQUIRE(image.channels == 3);
        // Half floats, RGBE's shared exponent and 8-bit sRGB each lose some precision.
        const float tolerance = std::string(ext) == ".pfm" ? 1e-6f : 0.02f;
        for (int i = 0; i < 6; ++i) {
            for (int c = 0; c < 3; ++c) {
                CHECK(image.pixels[static_cast<size_t>(3 * i + c)]
                      == Approx(values[i][c]).margin(tolerance));
            }
        }
    }
    CHECK(FileCount(dir) == 4); // no temporary file is left behind
}

TEST_CASE("writing replaces an existing image and fails cleanly", "[film][errors]") {
    const fs::path dir = OutputDir("replace");
    const std::string path = (dir / "out.pfm").string();
    WriteImage(path, {1, 1, 3, {1, 2, 3}});
    WriteImage(path, {1, 1, 3, {4, 5, 6}});
    CHECK(ReadImage(path).pixels[0] == 4);
    CHECK(FileCount(dir) == 1);
    CHECK_THROWS_WITH(WriteImage((dir / "out.tga").string(), {1, 1, 3, {1, 2, 3}}),
                      Catch::Contains("unsupported image format \".tga\""));
    CHECK_THROWS_AS(WriteImage((dir / "missing" / "out.exr").string(), {1, 1, 3, {1, 2, 3}}),
                    SceneError);
    CHECK_THROWS_WITH(WriteImage(path, {2, 2, 3, {1, 2, 3}}), Catch::Contains("do not match"));
    CHECK(FileCount(dir) == 1);
    CHECK_THROWS_WITH(ReadImage((dir / "absent.exr").string()), Catch::Contains("absent.exr"));
}

TEST_CASE("the test environment map and texture read as written", "[film]") {
    const Image sky = ReadImage(std::string(AETHER_TEST_DATA_DIR) + "/mixed/sky.exr");
    CHECK(sky.width == 4);
    CHECK(sky.height == 2);
    REQUIRE(sky.channels == 3);
    CHECK(sky.pixels[0] == Approx(1.0f)); // top left
    CHECK(sky.pixels[2] == Approx(0.25f));
    const Image checks = ReadImage(std::string(AETHER_TEST_DATA_DIR) + "/mixed/checks.png");
    CHECK(checks.width == 2);
    CHECK(checks.channels == 3);
    const Image raw = ReadImage(std::string(AETHER_TEST_DATA_DIR) + "/mixed/checks.png", true);
    for (size_t i = 0; i < raw.pixels.size(); ++i) {
        // 0 and 1 are fixed points of the sRGB curve; anything between would differ.
        CHECK(raw.pixels[i] == Approx(checks.pixels[i]).margin(1e-6));
    }
}
