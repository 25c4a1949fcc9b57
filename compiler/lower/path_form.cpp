#include "lower/path_form.h"

#include <algorithm>

namespace aether::lower {

namespace {

// Candidate form's strategy at slot base + t, none where it is the root's (read at run time).
std::optional<SlotStrategy> StrategyAt(const PathForm& form, int64_t t) {
    const int64_t own = t - form.length.offset;
    if (own < 0) {
        return std::nullopt;
    }
    return form.suffix[static_cast<size_t>(own)];
}

} // namespace

std::optional<PathForm> SliceForm(const PathForm& path, const std::string& pathName,
                                  const SlotIndex& begin, const SlotIndex& end) {
    if (path.root.empty() && begin.base.empty() && end.base.empty()) {
        // Every strategy is known: slice them, clamped as Slice clamps.
        const auto size = static_cast<int64_t>(path.suffix.size());
        const int64_t b = std::clamp<int64_t>(begin.offset, 0, size);
        const int64_t e = std::clamp<int64_t>(end.offset, b, size);
        PathForm sliced;
        sliced.suffix.assign(path.suffix.begin() + b, path.suffix.begin() + e);
        return sliced;
    }
    PathForm sliced;
    sliced.root = pathName;
    sliced.begin = begin;
    if (end.base == begin.base) {
        sliced.length = {"", end.offset - begin.offset};
    } else if (begin.base.empty()) {
        sliced.length = {end.base, end.offset - begin.offset};
    } else {
        return std::nullopt;
    }
    return sliced;
}

std::optional<CandidatePairing> PairCandidates(const std::vector<PathForm>& forms) {
    if (forms.empty()) {
        return std::nullopt;
    }
    const PathForm& first = forms.front();
    for (const PathForm& f : forms) {
        if (f.root != first.root || f.length.base != first.length.base
            || (!f.root.empty() && f.begin != first.begin) || f.suffix.size() > kPathCapacity) {
            return std::nullopt;
        }
    }
    CandidatePairing pairing;
    pairing.base = first.length.base;
    for (const PathForm& f : forms) {
        pairing.counts.push_back(f.length.offset + static_cast<int64_t>(f.suffix.size()));
    }
    pairing.differences.resize(forms.size());
    for (size_t i = 0; i < forms.size(); ++i) {
        for (size_t j = 0; j < forms.size(); ++j) {
            if (pairing.counts[i] != pairing.counts[j]) {
                pairing.differences[i].push_back(std::nullopt);
                continue;
            }
            // Slots before both suffixes are the root's own in both: equal strategies.
            std::vector<SlotDifference> slots;
            for (int64_t t = std::min(forms[i].length.offset, forms[j].length.offset);
                 i != j && t < pairing.counts[i]; ++t) {
                const std::optional<SlotStrategy> own = StrategyAt(forms[i], t);
                const std::optional<SlotStrategy> other = StrategyAt(forms[j], t);
                if (!own || !other || *own != *other) {
                    slots.push_back({t, other});
                }
            }
            pairing.differences[i].push_back(std::move(slots));
        }
    }
    return pairing;
}

} // namespace aether::lower
