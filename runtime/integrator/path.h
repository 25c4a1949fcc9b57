// Light paths as compiled integrators build them (the language's `Path`): a fixed-capacity
// sequence of slots, each reserved for one strategy and filled by sampling it, with what each
// slot's sampling found out memoized beside its vertex: the strategy's conditional density of
// the vertex given the slots before it, and the throughput — the integrand's factors that the
// prefix determines divided by the prefix's density. Vertices and memos live once per pixel
// sample in a PathArena; a path's slots point at them, so slicing copies no vertex, and a
// path and its sub-paths never evaluate a density twice.
//
// Measures: a surface vertex's density is per unit area; an environment vertex's per unit
// solid angle. The camera's two slots (lens position, then the direction through the film)
// measure what a box-filtered pixel averages, so their importance over their density is 1 and
// both count as density 1 (MIS compares candidates that share them).
#pragma once

#include "bsdf/material.h"
#include "film/record_film.h"
#include "integrator/render_scene.h"
#include "integrator/vertex.h"
#include "integrator/vertex_strategy.h"
#include "math/rgb.h"
#include "sampler/sampler.h"

#include <algorithm>
#include <array>
#include <atomic>
#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace aether::rt {

// The strategies the runtime implements, which the language declares as `extern strategy`.
enum class StrategyId : uint8_t {
    SensorPosition,  // a point on the lens
    SensorDirection, // the ray through the film position of pixel (x, y), to its first hit
    BsdfBounce,      // a direction from the BSDF at the last vertex (with Russian roulette), to its
                     // first hit
    EmitterDirect,   // a point on an emitter chosen by power, for the last vertex to connect to
    // GeneratedStrategy(k) and after: the integrator's vertex strategies written in the
    // language (PathContext::strategies).
};

inline constexpr int kFirstGeneratedStrategy = 4;
constexpr StrategyId GeneratedStrategy(int k) {
    return static_cast<StrategyId>(kFirstGeneratedStrategy + k);
}

// Storage that constructing its owner leaves untouched: a path's 64 slots, or an arena's
// nodes, would otherwise be initialized on every Path(), Slice() and pixel sample.
template <class T>
union Uninitialized {
    Uninitialized() {}
    T value;
};

// What sampling one vertex found out, kept once per pixel sample and shared by every path that
// holds the vertex (slices copy a reference to it, not the vertex).
struct PathNode {
    Vertex vertex;
    // The unit direction from the vertex towards the one before it when it was sampled (the
    // vertices' difference, not the ray's direction, so that every density agrees on it).
    Vec3f wo;
    // The strategy's conditional density of the vertex given the ones before it, and whether
    // it is a Dirac lobe's (pdf then the lobe's discrete probability). A BSDF bounce's is
    // evaluated when first asked for (pdfPending until then: most bounces take part in no MIS
    // weight), from the previous node and what sampling kept for it here.
    mutable float pdf;
    mutable bool pdfPending;
    bool delta;
    StrategyId strategy;
    // The density another strategy gives the vertex, when sampling it found that on the way
    // (emitter sampling evaluates the BSDF there anyway, so it memoizes the bounce density).
    bool hasAlternative;
    StrategyId alternative;
    float alternativePdf;
    // A pending bounce density's Russian-roulette probability and Jacobian |cos θ| / d² (from
    // solid angle at the previous vertex to area here).
    float rouletteProbability;
    float jacobian;
    Rgb beta; // throughput up to and including this vertex
    // beta times the radiance the vertex emits towards the one before it: the contribution of
    // a path ending here (0 where the vertex emits nothing or beta is 0).
    Rgb contribution;
    const PathNode* previous; // the node before it when it was sampled (null for the first)
};

// The nodes of one pixel sample's paths: a fixed inline block, then heap blocks when a sample
// needs more. Nodes never move, so paths point at them.
class PathArena {
public:
    PathArena() = default;
    PathArena(const PathArena&) = delete;
    PathArena& operator=(const PathArena&) = delete;

    PathNode* Add() {
        return count_ < kBlock ? &first_[static_cast<size_t>(count_++)].value : AddBlock();
    }
    // Gives back the last node added (a sampling that failed).
    void RemoveLast() { --count_; }
    int32_t Size() const { return count_; }
    // Forgets every node (a new pixel sample), keeping the blocks for reuse.
    void Clear() { count_ = 0; }

private:
    static constexpr int kBlock = 64;
    PathNode* AddBlock();
    using Block = std::array<Uninitialized<PathNode>, kBlock>;
    Block first_;
    std::vector<std::unique_ptr<Block>> overflow_;
    int32_t count_ = 0;
};

// An error of the integrator program found while it runs (a full path, an index out of
// range), with the source position of the operation: the render stops and reports it.
class IntegratorError : public std::runtime_error {
public:
    IntegratorError(const char* where, const std::string& what)
        : std::runtime_error(std::string(where) + ": error: " + what) {}
};

// The render was interrupted (Ctrl-C) while an integrator ran: thrown out of the integrator's
// loops so that none of them, however long, outlasts the interrupt.
struct RenderInterrupted {};

// Out of line and cold, so that the inline operations that check for them stay small.
[[noreturn]] void ThrowPathFull(const char* where);
// An operation a joined path (concat, reverse) does not have yet, at the join's position.
[[noreturn]] void ThrowJoined(const char* where, const char* operation);
[[noreturn]] void ThrowInterrupted();

// What the host lets a running integrator see of the render: whether it was interrupted, and
// the film that `film.record` adds to (null where the integrator records nothing).
struct RenderControl {
    const std::atomic<bool>* interrupted = nullptr;
    RecordFilm* records = nullptr;
};

// What a pixel sample's paths share: the scene, the sampler, the film position, the arena
// their vertices live in.
struct PathContext {
    const RenderScene* scene;
    Sampler* sampler;
    Vec2f pFilm;
    PathArena* arena;
    const RenderControl* control = nullptr;
    SampleRecords* records = nullptr; // this sample's film.record calls
    // Russian roulette starts at this many segments (Mitsuba's rr_depth).
    int rouletteDepth = 5;
    // The integrator's vertex strategies written in the language, by GeneratedStrategy index.
    const VertexStrategy* strategies = nullptr;

    // film.record(p, value): a contribution to the pixel that film position p lies in.
    void Record(Vec2f p, const Rgb& value) const {
        if (records) {
            records->Record(p, value);
        }
    }

    // Called once per iteration of an integrator's while loops.
    void CheckInterrupt() const {
        if (control && control->interrupted
            && control->interrupted->load(std::memory_order_relaxed)) [[unlikely]] {
            ThrowInterrupted();
        }
    }
};

class Path {
public:
    static constexpr int kCapacity = 64;

    explicit Path(const PathContext& context) : context_(&context) {}
    // Copies only the slots in use; a copy of a view (SliceView) is an ordinary path.
    Path(const Path& other) : context_(other.context_) { CopyFrom(other); }
    Path& operator=(const Path& other) {
        if (this != &other) {
            context_ = other.context_;
            CopyFrom(other);
        }
        return *this;
    }

    // Slots so far: reserved ones before sample(), sampled ones after (a sampling that fails —
    // a ray leaving a scene without environment, Russian roulette, a zero BSDF value — ends
    // the path there, and the failed slot is dropped).
    int64_t Size() const { return failed_ ? vertexCount_ : slotCount_; }
    // Reserves the next slot; a full path is an error of the integrator, reported at `where`
    // (its source position).
    void Append(StrategyId strategy, int64_t x = 0, int64_t y = 0,
                const char* where = "integrator") {
        if (slotCount_ == kCapacity) [[unlikely]] {
            ThrowPathFull(where);
        }
        if (joined_) [[unlikely]] {
            ThrowJoined(joined_, "append");
        }
        OwnSlot(slotCount_++) = {strategy, static_cast<int32_t>(x), static_cast<int32_t>(y),
                                 nullptr};
    }
    // Samples the reserved slots in order.
    void Sample();

    const Vertex& operator[](int64_t i) const { return VertexAt(static_cast<int>(i)); }
    const Vertex& Back() const {
        if (vertexCount_ == 0) [[unlikely]] {
            throw IntegratorError("integrator", "back() of a path without vertices");
        }
        return VertexAt(vertexCount_ - 1);
    }
    // project(path): the film position (pixels, origin top-left) where the path's second vertex
    // is seen from its first, a point on the lens: for a camera ray through a pixel, the film
    // position it was sampled through; NaN where the path does not start at the sensor or its
    // second vertex maps outside the film (a splat there is dropped).
    Vec2f FilmPosition() const;
    // Slots [i, j) (clamped to the path), sharing their vertices with this path; memos stay
    // valid for prefixes (i = 0).
    Path Slice(int64_t i, int64_t j) const;
    // The same slots as a view that reads this path's slots instead of copying them, valid only
    // while this path is neither assigned nor destroyed: the integrator back end uses it where
    // it can tell (combine's candidates, a slice that a block extends). Slots appended to a
    // view are its own, after the shared ones (sampled slots never change, so nothing written
    // is shared). A Slice where [i, j) reaches slots not sampled yet, which sampling this path
    // would change.
    Path SliceView(int64_t i, int64_t j) const;
    // p.concat(q): p's sampled vertices, then q's; p.reverse(): p's in the opposite order.
    // The vertices are shared, not copied. Their densities and the integrand are those of the
    // order they were sampled in, so a joined path (a reversal, a concatenation other than of
    // pieces of one path put back in order, and slices of one) answers size(), back(), slice() and
    // project() but not pdf(), the integrand, MIS weights or appends: those are IntegratorErrors at
    // `where`, the join's position, until reversed densities exist. Both need every reserved slot
    // sampled.
    Path Concat(const Path& other, const char* where) const;
    Path Reverse(const char* where) const;
    bool Joined() const { return joined_ != nullptr; }
    // Whether every reserved slot holds a vertex.
    bool Complete() const { return vertexCount_ == slotCount_ && slotCount_ > 0; }

    // The density of the whole path: the product of its slots' conditional densities.
    float Pdf() const;
    // The measurement contribution divided by the density (0 for an incomplete path).
    Rgb Contribution() const {
        if (joined_) [[unlikely]] {
            ThrowJoined(joined_, "the integrand");
        }
        if (!Complete() || vertexCount_ < 2) {
            return Rgb(0);
        }
        const PathNode& last = NodeAt(vertexCount_ - 1);
        // The memo holds unless the slice does not begin where the vertex's path did.
        return last.previous == SlotAt(vertexCount_ - 2).node ? last.contribution
                                                              : ContributionWithoutMemo();
    }
    Rgb Integrand() const { return Contribution() * Pdf(); }

    // The density that `strategy` would give vertex i given the vertices before it, evaluated.
    float StrategyPdf(StrategyId strategy, int64_t i) const;
    // The same from what sampling memoized where it can (the slot's own strategy, or the one
    // its sampling evaluated on the way), evaluated otherwise. Equal to StrategyPdf.
    float MemoizedPdf(StrategyId strategy, int64_t i) const;
    StrategyId Strategy(int64_t i) const { return SlotAt(static_cast<int>(i)).strategy; }
    // The memoized density of sampled vertex i under its own strategy, and whether it is a
    // Dirac lobe's (which no other strategy can sample); 0 and false for a slot not sampled.
    float SlotPdf(int64_t i) const {
        return Sampled(i) ? NodePdf(NodeAt(static_cast<int>(i))) : 0.0f;
    }
    bool SlotDelta(int64_t i) const { return Sampled(i) && NodeAt(static_cast<int>(i)).delta; }
    int64_t SlotCount() const { return slotCount_; }
    // The slots (bit k for slot k) whose strategy differs from the other path's slot k, or
    // that only one of the two has.
    uint64_t SlotsDifferingFrom(const Path& other) const;

private:
    struct Slot {
        StrategyId strategy;
        int32_t x, y;
        const PathNode* node; // its vertex once sampled
    };

    void CopyFrom(const Path& other);
    // Slice and SliceView: the slots shared (where all are sampled) or copied.
    Path Sliced(int64_t i, int64_t j, bool share) const;
    // Copies slots [begin, end) to the same number of own slots from `at` on.
    void CopySlots(const Path& from, int begin, int end, int at);
    bool Sampled(int64_t i) const { return i >= 0 && i < vertexCount_; }
    // Writes go to the path's own slots, which begin after the shared ones (i >= sharedCount_);
    // reads of the shared ones go through shared_.
    Slot& OwnSlot(int i) { return slots_[static_cast<size_t>(i)].value; }
    const Slot& SlotAt(int i) const {
        return (i < sharedCount_ ? shared_ : slots_.data())[i].value;
    }
    const PathNode& NodeAt(int i) const { return *SlotAt(i).node; }
    const Vertex& VertexAt(int i) const { return NodeAt(i).vertex; }
    // The unit direction from vertex i (whose node is `node`) towards vertex i - 1.
    Vec3f Wo(const PathNode& node, int i) const;

    Rgb ContributionWithoutMemo() const;
    // A sampled node's own density, evaluating a pending one.
    float NodePdf(const PathNode& node) const {
        return node.pdfPending ? PendingPdf(node) : node.pdf;
    }
    float PendingPdf(const PathNode& node) const;
    bool SampleSlot(int i, PathNode& node);
    bool SampleSensorPosition(int i, PathNode& node);
    bool SampleSensorDirection(int i, PathNode& node);
    bool SampleBsdfBounce(int i, PathNode& node);
    bool SampleEmitterDirect(int i, PathNode& node);
    bool SampleGenerated(int i, PathNode& node);
    static const PathNode* ScatteringPredecessor(int i, const PathNode& node);
    const VertexStrategy& Generated(StrategyId id) const {
        return context_->strategies[static_cast<int>(id) - kFirstGeneratedStrategy];
    }
    // The vertex the ray from vertex `from` in direction `w` reaches, if any.
    bool Trace(int from, Vec3f w, Vertex* v) const;
    // Slot i's probability of going on, from the node of slot i - 1.
    float RouletteProbability(int i, const PathNode& before) const;
    // The bounce density of `target` as the successor of vertex i - 1 (whose predecessor is
    // vertex i - 2).
    float BounceDensity(int i, const Vertex& target) const;
    // The BSDF at a vertex, and the direction back along the path at vertex i (whose node is
    // `node`) in its shading frame.
    const Bsdf& BsdfAt(const Vertex& v, BsdfScratch& scratch) const;
    Vec3f WoLocal(const PathNode& node, int i) const;
    // StrategyPdf for a vertex i that exists.
    float DensityAt(StrategyId strategy, int i) const;

    const PathContext* context_;
    int slotCount_ = 0, vertexCount_ = 0;
    bool failed_ = false;
    std::array<Uninitialized<Slot>, kCapacity> slots_;
    // A view's first sharedCount_ slots, another path's (0 for a path that owns all its slots).
    const Uninitialized<Slot>* shared_ = nullptr;
    int sharedCount_ = 0;
    // Where the path was joined (concat, reverse), for the errors of what it does not have.
    const char* joined_ = nullptr;
};

// Inline: integrators slice prefixes (i = 0) of paths they just sampled, which folds most of
// this away.
inline Path Path::Sliced(int64_t i, int64_t j, bool share) const {
    Path p(*context_);
    // Clamped to [0, slotCount_] so that a constant i = 0 folds away.
    const int begin = i <= 0 ? 0 : static_cast<int>(std::min<int64_t>(i, slotCount_));
    const int end = j <= begin ? begin : static_cast<int>(std::min<int64_t>(j, slotCount_));
    p.slotCount_ = end - begin;
    p.vertexCount_ = std::max(0, std::min(end, vertexCount_) - begin);
    p.failed_ = failed_ && end > vertexCount_;
    p.joined_ = joined_;
    // Slots not sampled yet would change under a view when this path is sampled; a view reads
    // one array (a range across this view's shared and own slots is copied).
    if (share && end <= vertexCount_ && (end <= sharedCount_ || begin >= sharedCount_)) {
        p.shared_ = (end <= sharedCount_ ? shared_ : slots_.data()) + begin;
        p.sharedCount_ = p.slotCount_;
    } else {
        p.CopySlots(*this, begin, end, 0);
    }
    return p;
}

// Inline: MIS weights ask for it once per differing slot of every pair of candidates.
inline float Path::MemoizedPdf(StrategyId strategy, int64_t index) const {
    const int i = static_cast<int>(index);
    if (joined_) [[unlikely]] {
        ThrowJoined(joined_, "an MIS weight");
    }
    if (i < 0 || i >= vertexCount_) {
        return 0;
    }
    const PathNode& node = NodeAt(i);
    // Memos hold only while the vertex follows the one it was sampled after.
    if (i == 0 || node.previous == SlotAt(i - 1).node) {
        if (strategy == node.strategy) {
            return NodePdf(node);
        }
        if (node.hasAlternative && strategy == node.alternative) {
            return node.alternativePdf;
        }
    }
    return DensityAt(strategy, i);
}

inline Path Path::Slice(int64_t i, int64_t j) const {
    return Sliced(i, j, false);
}

inline Path Path::SliceView(int64_t i, int64_t j) const {
    return Sliced(i, j, true);
}

} // namespace aether::rt
