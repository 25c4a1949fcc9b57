// film.record's film: one sample's records in a pixel count as one total (so the standard
// error is of the totals), sums do not depend on the order samples arrive in, and what lands
// outside the film or is not finite is dropped.
#include "film/image_io.h"
#include "film/record_film.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

using namespace aether::rt;

namespace {

Image Black(int w, int h) {
    return Image{w, h, 3, std::vector<float>(static_cast<size_t>(w * h * 3), 0.0f)};
}

} // namespace

TEST_CASE("a sample's records in one pixel are one total", "[film]") {
    RecordFilm film(2, 1);
    {
        SampleRecords a(&film);
        a.Record({0.25f, 0.5f}, Rgb(1));
        a.Record({0.75f, 0.5f}, Rgb(1)); // the same pixel: this sample's total there is 2
    }
    {
        SampleRecords b(&film);
        b.Record({0.5f, 0.5f}, Rgb(0)); // black: nothing recorded
    }
    Image image = Black(2, 1), error = Black(2, 1);
    film.AddTo(image, &error, 2);
    // Totals 2 and 0 over 2 samples: mean 1, sample variance of the mean ((4 + 0) / 2 - 1) / 1.
    CHECK(image.pixels[0] == 1.0f);
    CHECK(error.pixels[0] == Approx(1.0f));
    CHECK(image.pixels[3] == 0.0f);
    CHECK(error.pixels[3] == 0.0f);
}

TEST_CASE("records add to the estimate and its standard error in quadrature", "[film]") {
    RecordFilm film(1, 1);
    for (const float v : {1.0f, 3.0f}) {
        SampleRecords s(&film);
        s.Record({0.5f, 0.5f}, Rgb(v));
    }
    Image image = Black(1, 1), error = Black(1, 1);
    image.pixels = {0.5f, 0.5f, 0.5f};
    error.pixels = {0.75f, 0.75f, 0.75f};
    film.AddTo(image, &error, 2);
    CHECK(image.pixels[0] == 2.5f);
    // Records: mean 2, ((1 + 9) / 2 - 4) / 1 = 1; with the estimate's 0.75^2: sqrt(1.5625).
    CHECK(error.pixels[0] == Approx(1.25f));
}

TEST_CASE("records outside the film or not finite are dropped", "[film]") {
    RecordFilm film(2, 2);
    {
        SampleRecords s(&film);
        const float nan = std::numeric_limits<float>::quiet_NaN();
        s.Record({-0.5f, 0.5f}, Rgb(1));
        s.Record({2.0f, 0.5f}, Rgb(1));
        s.Record({nan, 0.5f}, Rgb(1));
        s.Record({0.5f, 0.5f}, Rgb(std::numeric_limits<float>::infinity()));
        s.Record({1.5f, 1.5f}, Rgb(2));
    }
    CHECK(film.Dropped() == 4);
    Image image = Black(2, 2);
    film.AddTo(image, nullptr, 1);
    CHECK(image.pixels[9] == 2.0f);
    CHECK(image.pixels[0] == 0.0f);
}

TEST_CASE("a sample recording into more pixels than it holds flushes early", "[film]") {
    RecordFilm film(16, 1);
    {
        SampleRecords s(&film);
        for (int x = 0; x < 16; ++x) {
            s.Record({static_cast<float>(x) + 0.5f, 0.5f}, Rgb(static_cast<float>(x)));
        }
    }
    Image image = Black(16, 1);
    film.AddTo(image, nullptr, 1);
    for (int x = 0; x < 16; ++x) {
        CHECK(image.pixels[static_cast<size_t>(x) * 3] == static_cast<float>(x));
    }
}
