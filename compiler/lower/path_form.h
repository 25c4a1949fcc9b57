// What the integrator back end knows at compile time of a path's slots, and what that tells
// about the MIS weights of combine's candidates. A path tracer's candidates are a prefix of
// the camera path and the same prefix shortened by one and completed by emitter sampling:
// they share every slot but the last, so a weight needs the densities of that one slot, and
// the back end can say so instead of leaving the runtime to compare every slot of every pair.
#pragma once

#include "lower/runtime_strategies.h"

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace aether::lower {

// The most slots a path holds (runtime/integrator/path.h, Path::kCapacity): appends to a full
// path do nothing.
inline constexpr size_t kPathCapacity = 64;

// base + offset: a slot index or count, where base is a C++ expression that the back end
// evaluates where it uses the index ("" for none, the index then the constant offset).
struct SlotIndex {
    std::string base;
    int64_t offset = 0;

    bool operator==(const SlotIndex&) const = default;
};

// The slots of a path value: slots [begin, begin + length) of the local path `root` (its C++
// name), then slots holding the strategies of `suffix`. A path built from Path() by appends
// has no root (nor begin and length) and all its strategies in the suffix. What the form
// says holds where the slices involved were not clamped, which the code using it checks: the
// path then has length + suffix.size() slots.
struct PathForm {
    std::string root;
    SlotIndex begin;
    SlotIndex length;
    std::vector<SlotStrategy> suffix;
};

// A slot where two candidates' strategies may differ: slot base + offset of both, and the
// strategy the other candidate holds there when the back end knows it (none: read it from the
// other candidate).
struct SlotDifference {
    int64_t offset;
    std::optional<SlotStrategy> other;
};

// What the forms of combine's candidates tell about their weights: candidate i has
// base + counts[i] slots; differences[i][j] lists the slots where candidate j's strategies may
// differ from candidate i's, in increasing order (empty for i = j), and is none where their
// numbers of slots differ (candidate j's density of candidate i's path is then 0).
struct CandidatePairing {
    std::string base;
    std::vector<int64_t> counts;
    std::vector<std::vector<std::optional<std::vector<SlotDifference>>>> differences;
};

// The form of slots [begin, end) of the path `pathName` of the given form (Slice's): the
// strategies themselves where the path has no root and the indices are constants, slots of
// pathName otherwise; none where the indices' bases differ and begin's is not none.
std::optional<PathForm> SliceForm(const PathForm& path, const std::string& pathName,
                                  const SlotIndex& begin, const SlotIndex& end);

// The pairing of candidates of the given forms, none unless all of them are slices of the
// same root from the same begin with lengths of the same base, or all have no root.
std::optional<CandidatePairing> PairCandidates(const std::vector<PathForm>& forms);

} // namespace aether::lower
