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
#include "estimator/mis.h"
#include "integrator/render_scene.h"
#include "integrator/vertex.h"
#include "math/rgb.h"
#include "sampler/sampler.h"

#include <array>
#include <bit>
#include <cstdint>
#include <initializer_list>
#include <memory>
#include <span>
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
};
inline constexpr int kStrategyCount = 4;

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
    // it is a Dirac lobe's (pdf then the lobe's discrete probability).
    float pdf;
    bool delta;
    StrategyId strategy;
    // The density another strategy gives the vertex, when sampling it found that on the way
    // (emitter sampling evaluates the BSDF there anyway, so it memoizes the bounce density).
    bool hasAlternative;
    StrategyId alternative;
    float alternativePdf;
    Rgb beta;                 // throughput up to and including this vertex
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

// What a pixel sample's paths share: the scene, the sampler, the film position, the arena
// their vertices live in.
struct PathContext {
    const RenderScene* scene;
    Sampler* sampler;
    Vec2f pFilm;
    PathArena* arena;
    // Russian roulette starts at this many segments (Mitsuba's rr_depth).
    int rouletteDepth = 5;
};

class Path {
public:
    static constexpr int kCapacity = 64;

    explicit Path(const PathContext& context) : context_(&context), read_(slots_.data()) {}
    // Copies only the slots in use; a copy of a view (SliceView) is an ordinary path.
    Path(const Path& other) : context_(other.context_), read_(slots_.data()) { CopyFrom(other); }
    Path& operator=(const Path& other) {
        if (this != &other) {
            context_ = other.context_;
            CopyFrom(other);
            read_ = slots_.data();
        }
        return *this;
    }

    // Slots so far: reserved ones before sample(), sampled ones after (a sampling that fails —
    // a ray leaving a scene without environment, Russian roulette, a zero BSDF value — ends
    // the path there, and the failed slot is dropped).
    int64_t Size() const { return failed_ ? vertexCount_ : slotCount_; }
    // Reserves the next slot (nothing when the path is full).
    void Append(StrategyId strategy, int64_t x = 0, int64_t y = 0) {
        Own();
        if (slotCount_ == kCapacity) {
            return;
        }
        strategySlots_[static_cast<size_t>(strategy)] |= uint64_t{1} << slotCount_;
        SlotAt(slotCount_++) = {strategy, static_cast<int32_t>(x), static_cast<int32_t>(y),
                                nullptr};
    }
    // Samples the reserved slots in order.
    void Sample();

    const Vertex& operator[](int64_t i) const { return VertexAt(static_cast<int>(i)); }
    const Vertex& Back() const { return VertexAt(vertexCount_ - 1); }
    // Slots [i, j) (clamped to the path), sharing their vertices with this path; memos stay
    // valid for prefixes (i = 0).
    Path Slice(int64_t i, int64_t j) const;
    // The same slots as a view that reads this path's slots instead of copying them, valid only
    // while this path is neither assigned nor destroyed: the integrator back end uses it for
    // combine's candidates where it can tell. Appending to or sampling a view first gives it
    // its own slots. A Slice where [i, j) reaches slots not sampled yet, which sampling this
    // path would change.
    Path SliceView(int64_t i, int64_t j) const;
    // Whether every reserved slot holds a vertex.
    bool Complete() const { return vertexCount_ == slotCount_ && slotCount_ > 0; }

    // The density of the whole path: the product of its slots' conditional densities.
    float Pdf() const;
    // The measurement contribution divided by the density (0 for an incomplete path).
    Rgb Contribution() const;
    Rgb Integrand() const { return Contribution() * Pdf(); }

    // The density that `strategy` would give vertex i given the vertices before it, evaluated.
    float StrategyPdf(StrategyId strategy, int64_t i) const;
    // The same from what sampling memoized where it can (the slot's own strategy, or the one
    // its sampling evaluated on the way), evaluated otherwise. Equal to StrategyPdf.
    float MemoizedPdf(StrategyId strategy, int64_t i) const;
    StrategyId Strategy(int64_t i) const { return SlotAt(static_cast<int>(i)).strategy; }
    // The memoized density of sampled vertex i under its own strategy, and whether it is a
    // Dirac lobe's (which no other strategy can sample); 0 and false for a slot not sampled.
    float SlotPdf(int64_t i) const { return Sampled(i) ? NodeAt(static_cast<int>(i)).pdf : 0.0f; }
    bool SlotDelta(int64_t i) const { return Sampled(i) && NodeAt(static_cast<int>(i)).delta; }
    int64_t SlotCount() const { return slotCount_; }
    // The slots (bit k for slot k) whose strategy differs from the other path's slot k.
    uint64_t SlotsDifferingFrom(const Path& other) const {
        uint64_t differ = 0;
        for (int s = 0; s < kStrategyCount; ++s) {
            differ |= strategySlots_[static_cast<size_t>(s)]
                      ^ other.strategySlots_[static_cast<size_t>(s)];
        }
        return differ;
    }

private:
    struct Slot {
        StrategyId strategy;
        int32_t x, y;
        const PathNode* node; // its vertex once sampled
    };

    void CopyFrom(const Path& other);
    // Slice and SliceView: the slots shared (where all are sampled) or copied.
    Path Sliced(int64_t i, int64_t j, bool share) const;
    // Gives a view its own copy of its slots before they are changed.
    void Own() {
        if (read_ != slots_.data()) {
            CopyFrom(*this);
            read_ = slots_.data();
        }
    }
    bool Sampled(int64_t i) const { return i >= 0 && i < vertexCount_; }
    // Writes go to the path's own slots (after Own()), reads through read_.
    Slot& SlotAt(int i) { return slots_[static_cast<size_t>(i)].value; }
    const Slot& SlotAt(int i) const { return read_[i].value; }
    const PathNode& NodeAt(int i) const { return *SlotAt(i).node; }
    const Vertex& VertexAt(int i) const { return NodeAt(i).vertex; }
    // The unit direction from vertex i towards vertex i - 1.
    Vec3f Wo(int i) const;

    bool SampleSlot(int i, PathNode& node);
    bool SampleSensorPosition(int i, PathNode& node);
    bool SampleSensorDirection(int i, PathNode& node);
    bool SampleBsdfBounce(int i, PathNode& node);
    bool SampleEmitterDirect(int i, PathNode& node);
    // The vertex the ray from vertex `from` in direction `w` reaches, if any.
    bool Trace(int from, Vec3f w, Vertex* v) const;
    float RouletteProbability(int i) const;
    // The bounce density of `target` as the successor of vertex i - 1 (whose predecessor is
    // vertex i - 2).
    float BounceDensity(int i, const Vertex& target) const;
    // The BSDF at vertex i, and the direction back along the path there in its shading frame.
    const Bsdf& BsdfAt(int i, BsdfScratch& scratch) const;
    Vec3f WoLocal(int i) const;
    // StrategyPdf for a vertex i that exists.
    float DensityAt(StrategyId strategy, int i) const;

    const PathContext* context_;
    int slotCount_ = 0, vertexCount_ = 0;
    bool failed_ = false;
    // Per strategy, the slots reserved for it (bit k for slot k): comparing two paths'
    // strategies is then a few word operations (Combinations does it for every pair).
    std::array<uint64_t, kStrategyCount> strategySlots_{};
    std::array<Uninitialized<Slot>, kCapacity> slots_;
    // The slots read: slots_, or for a view another path's.
    const Uninitialized<Slot>* read_;
};

// Why the strategies cannot render the scene (a material without a sampling strategy), empty
// when they can.
std::string UnsupportedScene(const RenderScene& scene, std::span<const StrategyId> strategies);

class Combinations;

// A candidate of combine<h>(...): one of the paths, and its MIS weight, computed when asked for.
struct Combination {
    const Path* path;
    const Combinations* of;
    int index; // among the candidates

    float Weight() const;
    // Weight() * value without computing the weight where value is 0 (the weight is finite,
    // so the product is the same): most candidates of a path tracer contribute nothing.
    Rgb Weighted(const Rgb& value) const { return value.IsBlack() ? Rgb(0) : value * Weight(); }
};

// The candidates that were sampled completely, with weights of heuristic h over all of them:
// every candidate's strategies are evaluated on every complete candidate (slots where two
// candidates use the same strategy give equal factors and are skipped).
class Combinations {
public:
    Combinations(MisHeuristic heuristic, std::initializer_list<const Path*> paths);

    const Combination* begin() const { return items_.data(); }
    const Combination* end() const { return items_.data() + count_; }

private:
    friend struct Combination;
    static constexpr int kMaxCandidates = 64;
    float Weight(int i) const;

    MisHeuristic heuristic_;
    int candidateCount_ = 0;
    std::array<const Path*, kMaxCandidates> candidates_;
    std::array<Combination, kMaxCandidates> items_;
    int count_ = 0;
};

inline float Combination::Weight() const {
    return of->Weight(index);
}

} // namespace aether::rt
