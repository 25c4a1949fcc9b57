// Light paths in fixed-capacity storage: the maximum length is a compile-time parameter, so a
// path lives on the stack (or inside a per-thread object) and building one allocates nothing.
#pragma once

#include "math/rgb.h"
#include "math/vector.h"

#include <array>
#include <cassert>
#include <cstddef>

namespace aether::rt {

// What bidirectional estimators keep per vertex: the point, its shading normal, the
// throughput up to it, and the densities of reaching it from either end (solid angle times
// the geometry term, i.e. area measure).
struct PathVertex {
    Vec3f p, n;
    Rgb beta{1.0f};
    float pdfFwd = 0, pdfRev = 0;
    int material = -1, emitter = -1;
    bool delta = false;
};

template <typename Vertex, std::size_t Capacity>
class PathStorage {
public:
    static constexpr std::size_t kCapacity = Capacity;

    constexpr std::size_t Size() const { return size_; }
    constexpr bool Empty() const { return size_ == 0; }
    constexpr bool Full() const { return size_ == Capacity; }
    constexpr void Clear() { size_ = 0; }

    // Appends v; returns false (and leaves the path unchanged) when the path is full, so a
    // caller ends the path there instead of writing past it.
    constexpr bool Append(const Vertex& v) {
        if (size_ == Capacity) {
            return false;
        }
        vertices_[size_++] = v;
        return true;
    }
    constexpr void PopBack() {
        assert(size_ > 0);
        --size_;
    }

    constexpr Vertex& operator[](std::size_t i) {
        assert(i < size_);
        return vertices_[i];
    }
    constexpr const Vertex& operator[](std::size_t i) const {
        assert(i < size_);
        return vertices_[i];
    }
    constexpr Vertex& Back() { return (*this)[size_ - 1]; }
    constexpr const Vertex& Back() const { return (*this)[size_ - 1]; }

    constexpr Vertex* begin() { return vertices_.data(); }
    constexpr Vertex* end() { return vertices_.data() + size_; }
    constexpr const Vertex* begin() const { return vertices_.data(); }
    constexpr const Vertex* end() const { return vertices_.data() + size_; }

private:
    std::array<Vertex, Capacity> vertices_{};
    std::size_t size_ = 0;
};

} // namespace aether::rt
