// The language's `[Path]`: a fixed-capacity array of paths, stored inline so that building one
// per pixel sample allocates nothing. Appending to a full array, or reading past its end, is
// an error of the integrator (IntegratorError) at the operation's source position.
#pragma once

#include "integrator/path.h"

#include <array>
#include <cstdint>
#include <new>
#include <span>
#include <string>

namespace aether::rt {

class PathArray {
public:
    static constexpr int kCapacity = 64;

    PathArray() = default;
    PathArray(const PathArray& other) { CopyFrom(other); }
    PathArray& operator=(const PathArray& other) {
        if (this != &other) {
            count_ = 0;
            CopyFrom(other);
        }
        return *this;
    }

    void Append(const Path& path, const char* where = "integrator") {
        if (count_ == kCapacity) [[unlikely]] {
            throw IntegratorError(where, "append to a full [Path] (an array holds at most "
                                             + std::to_string(kCapacity) + " paths)");
        }
        Path* p = new (&paths_[static_cast<size_t>(count_)].value) Path(path);
        pointers_[static_cast<size_t>(count_++)] = p;
    }
    int64_t Size() const { return count_; }
    const Path& operator[](int64_t i) const {
        if (i < 0 || i >= count_) [[unlikely]] {
            throw IntegratorError("integrator", "index " + std::to_string(i)
                                                    + " out of range of a [Path] of "
                                                    + std::to_string(count_));
        }
        return *pointers_[static_cast<size_t>(i)];
    }
    // The paths, for combine's weights.
    std::span<const Path* const> Pointers() const {
        return {pointers_.data(), static_cast<size_t>(count_)};
    }
    const Path* const* begin() const { return pointers_.data(); }
    const Path* const* end() const { return pointers_.data() + count_; }

private:
    void CopyFrom(const PathArray& other) {
        for (int i = 0; i < other.count_; ++i) {
            Append(other[i]);
        }
    }

    // Paths are trivially destructible: nothing to do when the array goes.
    static_assert(std::is_trivially_destructible_v<Path>);
    std::array<Uninitialized<Path>, kCapacity> paths_;
    std::array<const Path*, kCapacity> pointers_;
    int count_ = 0;
};

} // namespace aether::rt
