// combine<h>(c1, ..., cN): the multiple-importance-sampling weights of candidate paths that
// sample the same integrand with different strategies. A candidate's weight compares its own
// density with every other candidate's at its vertices; a slot where two candidates hold the
// same strategy gives both the same factor, so only the slots where they differ are evaluated,
// as ratios of densities (no density of a whole path is formed, and none overflows).
//
// Two ways in: `Combinations` finds the differing slots at run time, for any candidates; a
// compiled integrator whose candidates' strategies the compiler knows (slices of one path,
// extended by known strategies) forms the ratios of the slots that can differ itself
// (`SlotDensityRatio`, `WeightFromRatios`, `CombinationOf`), with the same results bit for bit.
#pragma once

#include "estimator/mis.h"
#include "integrator/path.h"
#include "math/rgb.h"

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <initializer_list>
#include <span>

namespace aether::rt {

// The factor slot k of `path` contributes to another candidate's density over path's own,
// where the other candidate's slot k holds strategy `other`: 1 where that is path's own
// strategy; 0 where path's vertex there is a Dirac lobe's (which no other strategy samples);
// -1 where path's own density there is 0 (a bounce's, evaluated late: path could not have
// been sampled, and takes weight 0); the other strategy's density over path's own otherwise.
inline float SlotDensityRatio(const Path& path, int64_t k, StrategyId other) {
    if (path.Strategy(k) == other) {
        return 1;
    }
    if (path.SlotDelta(k)) {
        return 0;
    }
    const float own = path.SlotPdf(k);
    if (!(own > 0)) {
        return -1;
    }
    return path.MemoizedPdf(other, k) / own;
}

// A slot and the strategy another candidate holds there.
struct SlotStrategy {
    int64_t slot;
    StrategyId strategy;
};

// The product of SlotDensityRatio over the given slots (in increasing order): -1 as soon as
// one factor is, and no further factor once the product is 0.
inline float SlotDensityRatio(const Path& path, std::initializer_list<SlotStrategy> slots) {
    float r = 1;
    for (const SlotStrategy& s : slots) {
        if (!(r > 0)) {
            break;
        }
        const float f = SlotDensityRatio(path, s.slot, s.strategy);
        if (f < 0) {
            return -1;
        }
        r *= f;
    }
    return r;
}

// Candidate `other`'s density of `path` over path's own: the product over the slots where
// their strategies differ; 0 where other has a different number of slots.
float DensityRatio(const Path& path, const Path& other);

// The weight of heuristic h for candidate i from its ratios r_j, every candidate's density of
// candidate i's path over its own (r_i = 1): 0 where one is negative. The balance and power
// heuristics are 1 / Σ r_j and 1 / Σ r_j², summed in candidate order (an overflowing ratio
// gives weight 0, its limit).
inline float WeightFromRatios(MisHeuristic h, std::span<const float> ratios, size_t i) {
    for (const float r : ratios) {
        if (r < 0) {
            return 0;
        }
    }
    if (h == MisHeuristic::Balance || h == MisHeuristic::Power) {
        float sum = 0;
        for (const float r : ratios) {
            sum += h == MisHeuristic::Power ? r * r : r;
        }
        return 1 / sum;
    }
    return MisWeight(h, ratios, i);
}

inline float WeightFromRatios(MisHeuristic h, std::initializer_list<float> ratios, size_t i) {
    return WeightFromRatios(h, std::span<const float>(ratios.begin(), ratios.size()), i);
}

// The most candidates one combine takes (the weight keeps one ratio per candidate).
inline constexpr size_t kMaxCombineCandidates = 64;

// The weight of heuristic h for candidate i of combine's candidates (complete or not), from
// the slots where their strategies differ, found at run time.
float CandidateWeight(MisHeuristic h, std::span<const Path* const> candidates, int i);

// A candidate of combine<h>(...): one of the paths, and its MIS weight, computed when asked for.
struct Combination {
    const Path* path;
    MisHeuristic heuristic;
    std::span<const Path* const> candidates;
    int index; // among the candidates

    float Weight() const { return CandidateWeight(heuristic, candidates, index); }
    // Weight() * value without computing the weight where value is 0 (the weight is finite,
    // so the product is the same): most candidates of a path tracer contribute nothing.
    Rgb Weighted(const Rgb& value) const { return value.IsBlack() ? Rgb(0) : value * Weight(); }
};

// The candidates of combine<h>(c1, ..., cN) that were sampled completely, with their weights
// over all N. Lives where it is made (its combinations refer to its candidates).
template <size_t N>
class Combinations {
public:
    static_assert(N >= 1 && N <= kMaxCombineCandidates);

    Combinations(MisHeuristic heuristic, const Path* const (&paths)[N]) {
        std::copy_n(paths, N, candidates_.begin());
        for (size_t i = 0; i < N; ++i) {
            if (paths[i]->Complete()) {
                items_[static_cast<size_t>(count_++)] = {paths[i], heuristic, candidates_,
                                                         static_cast<int>(i)};
            }
        }
    }
    Combinations(const Combinations&) = delete;
    Combinations& operator=(const Combinations&) = delete;

    const Combination* begin() const { return items_.data(); }
    const Combination* end() const { return items_.data() + count_; }

private:
    std::array<const Path*, N> candidates_;
    std::array<Combination, N> items_;
    int count_ = 0;
};

// A Combination whose weight the compiled integrator computes itself: `weight` is a function
// of no arguments, called when the weight is asked for.
template <class WeightFn>
struct CombinationOf {
    const Path* path;
    WeightFn weight;

    float Weight() const { return weight(); }
    Rgb Weighted(const Rgb& value) const { return value.IsBlack() ? Rgb(0) : value * Weight(); }
};

template <class WeightFn>
CombinationOf(const Path*, WeightFn) -> CombinationOf<WeightFn>;

} // namespace aether::rt
