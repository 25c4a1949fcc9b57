// PCG32 (O'Neill 2014, "PCG: A Family of Simple Fast Space-Efficient Statistically Good
// Algorithms for Random Number Generation"): 64-bit state, 32-bit output, selectable stream.
// Header-only and allocation-free, because generated sampling code owns one per pixel/path.
#pragma once

#include <bit>
#include <cstdint>

namespace aether::rt {

class Pcg32 {
public:
    static constexpr uint64_t kDefaultState = 0x853c49e6748fea9bULL;
    static constexpr uint64_t kDefaultStream = 0xda3e39cb94b95bdbULL;

    constexpr Pcg32() = default;
    constexpr Pcg32(uint64_t initState, uint64_t stream) { Seed(initState, stream); }

    constexpr void Seed(uint64_t initState, uint64_t stream) {
        state_ = 0;
        inc_ = (stream << 1) | 1;
        NextUInt();
        state_ += initState;
        NextUInt();
    }

    constexpr uint32_t NextUInt() {
        const uint64_t old = state_;
        state_ = old * kMultiplier + inc_;
        const auto xorShifted = static_cast<uint32_t>(((old >> 18) ^ old) >> 27);
        const auto rot = static_cast<int>(old >> 59);
        return std::rotr(xorShifted, rot);
    }

    // Uniform in [0, 1): the top 23 bits fill a float's mantissa, so every value is exact and
    // 1 is never returned (a sampler mapping u = 1 onto a boundary would be wrong there).
    constexpr float NextFloat() { return static_cast<float>(NextUInt() >> 9) * 0x1p-23f; }

    // Jumps `delta` steps ahead (or back, as delta wraps) in O(log delta) (Brown 1994,
    // "Random Number Generation with Arbitrary Stride").
    constexpr void Advance(uint64_t delta) {
        uint64_t curMult = kMultiplier, curPlus = inc_, accMult = 1, accPlus = 0;
        while (delta > 0) {
            if (delta & 1) {
                accMult *= curMult;
                accPlus = accPlus * curMult + curPlus;
            }
            curPlus = (curMult + 1) * curPlus;
            curMult *= curMult;
            delta >>= 1;
        }
        state_ = accMult * state_ + accPlus;
    }

    constexpr bool operator==(const Pcg32&) const = default;

private:
    static constexpr uint64_t kMultiplier = 0x5851f42d4c957f2dULL;
    uint64_t state_ = kDefaultState;
    uint64_t inc_ = kDefaultStream;
};

} // namespace aether::rt
