#include "sampler/sampler.h"
#include "support/allocation_count.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <set>
#include <vector>

using namespace aether::rt;

TEST_CASE("scrambled Sobol pairs are (0, m, 2)-nets in every power-of-two prefix", "[sampler]") {
    // Each elementary interval of area 2^-m (2^a by 2^(m - a)) holds exactly one of the first
    // 2^m points of a pixel, for every dimension pair: the property that makes Sobol points
    // converge faster than independent ones. Independent points fail this almost surely.
    SobolSampler sampler(5);
    for (int pixel = 0; pixel < 4; ++pixel) {
        for (int m : {2, 4, 6, 8}) {
            const int n = 1 << m;
            for (int pair = 0; pair < 3; ++pair) {
                std::vector<Vec2f> points;
                for (int i = 0; i < n; ++i) {
                    sampler.StartPixelSample(pixel, 3 * pixel, static_cast<uint32_t>(i));
                    for (int skip = 0; skip < pair; ++skip) {
                        sampler.Get2D();
                    }
                    points.push_back(sampler.Get2D());
                }
                for (int a = 0; a <= m; ++a) {
                    std::set<std::pair<int, int>> cells;
                    for (Vec2f p : points) {
                        REQUIRE((p.x >= 0 && p.x < 1 && p.y >= 0 && p.y < 1));
                        cells.emplace(static_cast<int>(p.x * (1 << a)),
                                      static_cast<int>(p.y * (1 << (m - a))));
                    }
                    CHECK(cells.size() == static_cast<std::size_t>(n));
                }
            }
        }
    }
}

TEST_CASE("scrambled Sobol 1D dimensions are stratified and differ between pixels", "[sampler]") {
    SobolSampler sampler(1);
    std::vector<float> first;
    for (int pixel = 0; pixel < 2; ++pixel) {
        std::set<int> strata;
        for (uint32_t i = 0; i < 64; ++i) {
            sampler.StartPixelSample(pixel, 0, i);
            sampler.Get2D();
            const float u = sampler.Get1D();
            strata.insert(static_cast<int>(u * 64));
            if (pixel == 0) {
                first.push_back(u);
            } else {
                CHECK(u != first[i]);
            }
        }
        CHECK(strata.size() == 64);
    }
}

TEST_CASE("samplers are deterministic per (pixel, sample index) and allocate nothing",
          "[sampler]") {
    for (Sampler sampler : {Sampler(IndependentSampler(9)), Sampler(SobolSampler(9))}) {
        sampler.StartPixelSample(7, 8, 3);
        const float a = sampler.Get1D();
        const Vec2f b = sampler.Get2D();
        sampler.StartPixelSample(1, 1, 0); // unrelated work in between
        sampler.Get2D();
        const long long before = AllocationCount();
        sampler.StartPixelSample(7, 8, 3);
        CHECK(sampler.Get1D() == a);
        CHECK(sampler.Get2D() == b);
        CHECK(AllocationCount() == before);
    }
}

TEST_CASE("independent samples have the moments of uniforms", "[sampler]") {
    // Mean of 2^16 uniforms: standard error 1 / sqrt(12 · 65536) = 1.1e-3, so 5e-3 is 4.4 σ;
    // a sampler stuck in a corner or reusing one stream per pixel row is far outside it.
    IndependentSampler sampler(3);
    double sum = 0, sumSq = 0;
    const int n = 1 << 16;
    for (int i = 0; i < n; ++i) {
        sampler.StartPixelSample(i % 256, i / 256, 0);
        const float u = sampler.Get1D();
        sum += u;
        sumSq += u * u;
    }
    CHECK(sum / n == Approx(0.5).margin(5e-3));
    CHECK(sumSq / n == Approx(1.0 / 3).margin(5e-3));
}
