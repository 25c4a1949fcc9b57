#include "sampler/pcg32.h"

#include <catch2/catch.hpp>

#include <array>

using namespace aether::rt;

TEST_CASE("PCG32 reproduces the reference generator's output", "[sampler]") {
    // pcg32_srandom(42, 54) in the reference implementation's demo program.
    Pcg32 rng(42, 54);
    const std::array<uint32_t, 6> expected = {0xa15c02b7, 0x7b47f409, 0xba1d3330,
                                              0x83d2f293, 0xbfa4784b, 0xcbed606e};
    for (uint32_t e : expected) {
        CHECK(rng.NextUInt() == e);
    }
}

TEST_CASE("PCG32 advance matches stepping and runs backwards", "[sampler]") {
    Pcg32 stepped(7, 3), jumped(7, 3);
    for (int i = 0; i < 1000; ++i) {
        stepped.NextUInt();
    }
    jumped.Advance(1000);
    CHECK(jumped == stepped);
    jumped.Advance(static_cast<uint64_t>(-1000));
    CHECK(jumped == Pcg32(7, 3));
}

TEST_CASE("PCG32 floats lie in the unit interval, 1 excluded, with the right mean", "[sampler]") {
    Pcg32 rng(1, 1);
    double sum = 0;
    const int n = 100000;
    for (int i = 0; i < n; ++i) {
        const float u = rng.NextFloat();
        REQUIRE(u >= 0.0f);
        REQUIRE(u < 1.0f);
        sum += u;
    }
    CHECK(sum / n == Approx(0.5).margin(0.005));
}

TEST_CASE("PCG32 streams differ", "[sampler]") {
    Pcg32 a(1, 1), b(1, 2);
    int equal = 0;
    for (int i = 0; i < 100; ++i) {
        equal += a.NextUInt() == b.NextUInt();
    }
    CHECK(equal < 3);
}
