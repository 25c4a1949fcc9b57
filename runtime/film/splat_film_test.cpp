#include "film/film.h"
#include "film/image_io.h"
#include "film/splat_film.h"

#include <OpenImageIO/imageio.h>
#include <catch2/catch.hpp>

#include <algorithm>
#include <filesystem>
#include <limits>
#include <stdexcept>

using namespace aether::rt;
namespace fs = std::filesystem;

namespace {

fs::path OutputDir(const std::string& name) {
    const fs::path dir = fs::temp_directory_path() / ("aether_splat_test_" + name);
    fs::remove_all(dir);
    fs::create_directories(dir);
    return dir;
}

} // namespace

TEST_CASE("splats are filtered sums and not weighted means", "[film]") {
    SplatFilm box(3, 3, PixelFilter::Box());
    box.AddSplat({1.5f, 1.5f}, Rgb(1, 2, 3));
    box.AddSplat({1.2f, 1.9f}, Rgb(0.5f));
    CHECK(box.Sum(1, 1) == Rgb(1.5f, 2.5f, 3.5f));
    CHECK(box.Sum(0, 1) == Rgb(0));

    // Through the Gaussian, a splat spreads with the filter's (unnormalized) weights.
    const PixelFilter gaussian = PixelFilter::Gaussian();
    SplatFilm spread(5, 5, gaussian);
    spread.AddSplat({2.5f, 2.5f}, Rgb(1));
    CHECK(spread.Sum(2, 2).r == Approx(gaussian.Evaluate({0, 0})).epsilon(1e-6));
    CHECK(spread.Sum(3, 1).g == Approx(gaussian.Evaluate({1, 1})).epsilon(1e-6));
    CHECK(spread.Sum(0, 0).b == Approx(gaussian.Evaluate({2, 2})).margin(1e-9));
}

TEST_CASE("non-finite and oversized splats are dropped and counted", "[film]") {
    SplatFilm film(2, 2, PixelFilter::Box());
    film.AddSplat({0.5f, 0.5f}, Rgb(std::numeric_limits<float>::quiet_NaN()));
    film.AddSplat({0.5f, 0.5f}, Rgb(1e5f, 0, 0)); // above the 2^16 a splat may carry
    film.AddSplat({std::numeric_limits<float>::infinity(), 0.5f}, Rgb(1));
    film.AddSplat({0.5f, 0.5f}, Rgb(-0.25f));
    CHECK(film.Sum(0, 0) == Rgb(-0.25f));
    CHECK(film.DroppedSplats() == 3);
}

TEST_CASE("splats are added to a rendered image with their scale", "[film]") {
    SplatFilm splats(2, 1, PixelFilter::Box());
    splats.AddSplat({1.5f, 0.5f}, Rgb(2, 4, 6));
    Image image{2, 1, 3, {1, 1, 1, 1, 1, 1}};
    splats.AddTo(image, 0.25f);
    CHECK(image.pixels == std::vector<float>{1, 1, 1, 1.5f, 2, 2.5f});
    Image wrong{1, 1, 3, {0, 0, 0}};
    CHECK_THROWS_AS(splats.AddTo(wrong, 1), std::invalid_argument);
}

TEST_CASE("pixel variance and sample count come from the samples inside the pixel", "[film]") {
    Film film(2, 1, PixelFilter::Gaussian());
    film.AddSample({0.2f, 0.5f}, Rgb(1, 2, 0.5f));
    film.AddSample({0.9f, 0.1f}, Rgb(3, 2, 0.5f));
    CHECK(film.SampleCount(0, 0) == 2);
    CHECK(film.SampleCount(1, 0) == 0); // reached by the filter, but no sample lies inside it
    CHECK(film.Variance(0, 0) == Rgb(1, 0, 0));
    CHECK(film.Variance(1, 0) == Rgb(0));
    Film other(2, 1, PixelFilter::Gaussian());
    other.AddSample({0.5f, 0.5f}, Rgb(2));
    film.Merge(other);
    CHECK(film.SampleCount(0, 0) == 3);
    CHECK(film.Variance(0, 0).r == Approx(2.0f / 3.0f)); // samples 1, 3, 2
}

TEST_CASE("written images add splats and carry AOV channels", "[film]") {
    const fs::path dir = OutputDir("aovs");
    Film film(2, 1, PixelFilter::Box());
    film.AddSample({0.5f, 0.5f}, Rgb(0.25f));
    film.AddSample({0.5f, 0.5f}, Rgb(0.75f));
    film.AddSample({1.5f, 0.5f}, Rgb(1));
    SplatFilm splats(2, 1, PixelFilter::Box());
    splats.AddSplat({1.5f, 0.5f}, Rgb(2, 4, 6));
    const FilmOutput output{&splats, 0.5f, true};

    const std::string exr = (dir / "image.exr").string();
    film.Write(exr, output);
    const Image image = ReadImage(exr);
    REQUIRE(image.channels == 7);
    auto in = OIIO::ImageInput::open(exr);
    REQUIRE(in);
    const std::vector<std::string> names = in->spec().channelnames;
    std::vector<std::string> sorted = names;
    std::sort(sorted.begin(), sorted.end());
    CHECK(sorted
          == std::vector<std::string>{"B", "G", "R", "count", "variance.B", "variance.G",
                                      "variance.R"});
    // Channel order may follow the file's (alphabetical in EXR), so look channels up by name.
    auto channel = [&](int pixel, const std::string& name) {
        const auto c = std::find(names.begin(), names.end(), name) - names.begin();
        return image.pixels[static_cast<size_t>(pixel * 7 + c)];
    };
    // 32-bit floats: the values are exact.
    CHECK(channel(0, "R") == 0.5f);
    CHECK(channel(1, "G") == 1 + 0.5f * 4);
    CHECK(channel(0, "variance.B") == 0.0625f);
    CHECK(channel(0, "count") == 2);
    CHECK(channel(1, "count") == 1);

    const std::string pfm = (dir / "image.pfm").string();
    film.Write(pfm, output);
    CHECK(ReadImage(pfm).channels == 3);
    const Image variance = ReadImage((dir / "image.variance.pfm").string());
    const Image count = ReadImage((dir / "image.count.pfm").string());
    REQUIRE(variance.channels == 3);
    REQUIRE(count.channels == 1);
    CHECK(variance.pixels[0] == 0.0625f);
    CHECK(count.pixels == std::vector<float>{2, 1});

    film.Write((dir / "plain.exr").string());
    CHECK(ReadImage((dir / "plain.exr").string()).channels == 3);
}
