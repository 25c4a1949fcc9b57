// The per-pixel sample streams generated code draws its uniforms from, behind one interface
// (`Sampler`): independent PCG32 numbers, or Owen-scrambled Sobol points. A pixel sample is
// addressed by (pixel, sample index, dimension) alone, so a render is the same whatever the
// number of threads or the order of tiles. No call allocates.
#pragma once

#include "math/vector.h"
#include "sampler/hash.h"
#include "sampler/pcg32.h"
#include "sampler/sobol.h"

#include <cstdint>
#include <variant>

namespace aether::rt {

class IndependentSampler {
public:
    explicit IndependentSampler(uint64_t seed = 0) : seed_(seed) {}

    void StartPixelSample(int x, int y, uint32_t sampleIndex) {
        // One PCG stream per pixel; each sample starts 2^16 draws after the previous one.
        rng_.Seed(HashPixel(x, y, 0, seed_), HashPixel(x, y, 1, seed_));
        rng_.Advance(static_cast<uint64_t>(sampleIndex) << 16);
    }
    float Get1D() { return rng_.NextFloat(); }
    Vec2f Get2D() {
        const float u = rng_.NextFloat();
        return {u, rng_.NextFloat()};
    }

private:
    uint64_t seed_;
    Pcg32 rng_;
};

class SobolSampler {
public:
    explicit SobolSampler(uint64_t seed = 0) : seed_(seed) {}

    void StartPixelSample(int x, int y, uint32_t sampleIndex) {
        x_ = x;
        y_ = y;
        index_ = sampleIndex;
        dimension_ = 0;
    }
    float Get1D() {
        const uint64_t h = HashPixel(x_, y_, dimension_++, seed_);
        return BitsToFloat(Sample(ShuffledIndex(h), 0, static_cast<uint32_t>(h >> 32)));
    }
    // Both coordinates from one shuffled index: the pair keeps Sobol's 2D stratification.
    Vec2f Get2D() {
        const uint64_t h = HashPixel(x_, y_, dimension_++, seed_);
        const uint32_t index = ShuffledIndex(h);
        const uint64_t h2 = MixBits(h);
        return {BitsToFloat(Sample(index, 0, static_cast<uint32_t>(h >> 32))),
                BitsToFloat(Sample(index, 1, static_cast<uint32_t>(h2 >> 32)))};
    }

private:
    uint32_t ShuffledIndex(uint64_t h) const {
        return NestedUniformScramble(index_, static_cast<uint32_t>(h));
    }
    static uint32_t Sample(uint32_t index, int dimension, uint32_t seed) {
        return NestedUniformScramble(SobolBits(index, dimension), seed);
    }

    uint64_t seed_;
    int x_ = 0, y_ = 0;
    uint32_t index_ = 0, dimension_ = 0;
};

class Sampler {
public:
    using Variant = std::variant<IndependentSampler, SobolSampler>;

    explicit Sampler(Variant sampler) : sampler_(sampler) {}

    void StartPixelSample(int x, int y, uint32_t sampleIndex) {
        std::visit([&](auto& s) { s.StartPixelSample(x, y, sampleIndex); }, sampler_);
    }
    // Branches rather than std::visit: GCC calls a visit's table out of line, and these run
    // several times per path vertex.
    float Get1D() {
        if (auto* independent = std::get_if<IndependentSampler>(&sampler_)) {
            return independent->Get1D();
        }
        return std::get_if<SobolSampler>(&sampler_)->Get1D();
    }
    Vec2f Get2D() {
        if (auto* independent = std::get_if<IndependentSampler>(&sampler_)) {
            return independent->Get2D();
        }
        return std::get_if<SobolSampler>(&sampler_)->Get2D();
    }

private:
    Variant sampler_;
};

} // namespace aether::rt
