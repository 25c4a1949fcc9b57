// PCG32 (O'Neill, pcg-random.org, "pcg32_random_r"): a fixed, seedable stream, so every
// statistical test sees the same samples on every run and machine.
#pragma once

#include "vec.h"

#include <cstdint>
#include <cstdlib>

namespace aether::stats {

class PCG32 {
public:
    explicit PCG32(uint64_t seed, uint64_t stream = 0x2545F4914F6CDD1DULL)
        : inc_((stream << 1u) | 1u) {
        NextUInt();
        state_ += seed + SeedOffset();
        NextUInt();
    }

    uint32_t NextUInt() {
        uint64_t old = state_;
        state_ = old * 6364136223846793005ULL + inc_;
        auto xorshifted = static_cast<uint32_t>(((old >> 18u) ^ old) >> 27u);
        auto rot = static_cast<uint32_t>(old >> 59u);
        return (xorshifted >> rot) | (xorshifted << ((-rot) & 31u));
    }

    // 53 random bits: uniform in [0, 1), every double of the form k / 2^53.
    double NextDouble() {
        uint64_t hi = NextUInt() >> 5u, lo = NextUInt() >> 6u;
        return static_cast<double>((hi << 26u) | lo) * 0x1p-53;
    }

    Vec2d Next2D() {
        double a = NextDouble();
        return {a, NextDouble()};
    }

    // $AETHER_STATS_SEED_OFFSET (default 0) shifts every seed: rerunning the suite under other
    // offsets shows that no test passes by a lucky seed.
    static uint64_t SeedOffset() {
        static const uint64_t offset = [] {
            const char* s = std::getenv("AETHER_STATS_SEED_OFFSET");
            return s ? std::strtoull(s, nullptr, 10) * 0x9E3779B97F4A7C15ULL : 0;
        }();
        return offset;
    }

private:
    uint64_t state_ = 0;
    uint64_t inc_;
};

} // namespace aether::stats
