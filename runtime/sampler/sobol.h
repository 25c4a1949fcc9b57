// Owen-scrambled Sobol points (Burley 2020, "Practical Hash-based Owen Scrambling"): the first
// two Sobol dimensions, scrambled per dimension by a hash-based nested uniform scramble and
// with the point order shuffled per pixel and dimension, so higher dimensions are padded with
// independent (0, 2)-sequences instead of needing large tables of direction numbers.
#pragma once

#include "sampler/hash.h"

#include <array>
#include <cstdint>

namespace aether::rt {

namespace sobol_detail {

// Generator matrices as columns: dimension 0 is the van der Corput sequence, dimension 1 the
// one of the primitive polynomial x + 1 (direction numbers v_k = v_{k-1} ^ (v_{k-1} >> 1)).
constexpr std::array<uint32_t, 32> Dimension1Matrix() {
    std::array<uint32_t, 32> v{};
    v[0] = 1u << 31;
    for (int k = 1; k < 32; ++k) {
        v[k] = v[k - 1] ^ (v[k - 1] >> 1);
    }
    return v;
}
inline constexpr std::array<uint32_t, 32> kDimension1 = Dimension1Matrix();

} // namespace sobol_detail

// The index-th point of Sobol dimension 0 or 1, unscrambled, as 32 fixed-point bits.
constexpr uint32_t SobolBits(uint32_t index, int dimension) {
    if (dimension == 0) {
        return ReverseBits32(index);
    }
    uint32_t bits = 0;
    for (int k = 0; index != 0; index >>= 1, ++k) {
        if (index & 1) {
            bits ^= sobol_detail::kDimension1[k];
        }
    }
    return bits;
}

// Laine and Karras' hash in Burley's improved constants: every output bit depends only on
// the input bits below it, i.e. it permutes the binary tree of intervals (reversed order).
constexpr uint32_t LaineKarrasPermutation(uint32_t x, uint32_t seed) {
    x += seed;
    x ^= x * 0x6c50b47cu;
    x ^= x * 0xb82f1e52u;
    x ^= x * 0xc7afe638u;
    x ^= x * 0x8d22f6e6u;
    return x;
}

// Owen's nested uniform scramble of 32 fixed-point bits (a random permutation of each level
// of elementary intervals), realized by a hash.
constexpr uint32_t NestedUniformScramble(uint32_t x, uint32_t seed) {
    return ReverseBits32(LaineKarrasPermutation(ReverseBits32(x), seed));
}

// Bits to [0, 1): the top 24 bits, so that 1 is never returned.
constexpr float BitsToFloat(uint32_t bits) {
    return static_cast<float>(bits >> 8) * 0x1p-24f;
}

} // namespace aether::rt
