#include "integrator/combine.h"

#include <algorithm>
#include <bit>

namespace aether::rt {

float DensityRatio(const Path& path, const Path& other) {
    if (other.SlotCount() != path.SlotCount()) {
        return 0;
    }
    float r = 1;
    for (uint64_t differ = path.SlotsDifferingFrom(other); differ != 0 && r > 0;
         differ &= differ - 1) {
        const int k = std::countr_zero(differ);
        const float f = SlotDensityRatio(path, k, other.Strategy(k));
        if (f < 0) {
            return -1;
        }
        r *= f;
    }
    return r;
}

float CandidateWeight(MisHeuristic h, std::span<const Path* const> candidates, int i) {
    const size_t n = std::min(candidates.size(), kMaxCombineCandidates);
    if (i < 0 || static_cast<size_t>(i) >= n) {
        return 0;
    }
    const Path& path = *candidates[static_cast<size_t>(i)];
    std::array<float, kMaxCombineCandidates> ratios{};
    for (size_t j = 0; j < n; ++j) {
        ratios[j] = j == static_cast<size_t>(i) ? 1.0f : DensityRatio(path, *candidates[j]);
    }
    return WeightFromRatios(h, std::span<const float>(ratios.data(), n), static_cast<size_t>(i));
}

} // namespace aether::rt
