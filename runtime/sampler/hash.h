// Integer hashing for seeding per-pixel sample sequences and for scrambling.
#pragma once

#include <cstdint>

namespace aether::rt {

// A 64-bit finalizer with full avalanche (the "splitmix64" mix, Steele et al. 2014).
constexpr uint64_t MixBits(uint64_t v) {
    v ^= v >> 31;
    v *= 0x7fb5d329728ea185ULL;
    v ^= v >> 27;
    v *= 0x81dadef4bc2dd44dULL;
    v ^= v >> 33;
    return v;
}

// Hash of a pixel, a sampling dimension and a seed, so that sequences differ between pixels
// and dimensions but depend on nothing else (not on threads or tile order).
constexpr uint64_t HashPixel(int x, int y, uint32_t dimension, uint64_t seed) {
    const uint64_t key =
        (static_cast<uint64_t>(static_cast<uint32_t>(x)) << 32) | static_cast<uint32_t>(y);
    return MixBits(MixBits(key ^ MixBits(seed)) + dimension);
}

constexpr uint32_t ReverseBits32(uint32_t v) {
    v = ((v >> 1) & 0x55555555u) | ((v & 0x55555555u) << 1);
    v = ((v >> 2) & 0x33333333u) | ((v & 0x33333333u) << 2);
    v = ((v >> 4) & 0x0f0f0f0fu) | ((v & 0x0f0f0f0fu) << 4);
    v = ((v >> 8) & 0x00ff00ffu) | ((v & 0x00ff00ffu) << 8);
    return (v >> 16) | (v << 16);
}

} // namespace aether::rt
