// Light paths as compiled integrators build them (the language's `Path`): a fixed-capacity
// sequence of slots, each reserved for one strategy and filled by sampling it, with what each
// slot's sampling found out memoized beside its vertex: the strategy's conditional density of
// the vertex given the slots before it, and the throughput — the integrand's factors that the
// prefix determines divided by the prefix's density. Slicing a path keeps those memos, so a
// path and its sub-paths never evaluate a density twice.
//
// Measures: a surface vertex's density is per unit area; an environment vertex's per unit
// solid angle. The camera's two slots (lens position, then the direction through the film)
// measure what a box-filtered pixel averages, so their importance over their density is 1 and
// both count as density 1 (MIS compares candidates that share them).
#pragma once

#include "estimator/mis.h"
#include "integrator/render_scene.h"
#include "integrator/vertex.h"
#include "math/rgb.h"
#include "sampler/sampler.h"

#include <array>
#include <cstdint>
#include <initializer_list>
#include <span>
#include <string>

namespace aether::rt {

// The strategies the runtime implements, which the language declares as `extern strategy`.
enum class StrategyId : uint8_t {
    SensorPosition,  // a point on the lens
    SensorDirection, // the ray through the film position of pixel (x, y), to its first hit
    BsdfBounce,      // a direction from the BSDF at the last vertex (with Russian roulette), to its
                     // first hit
    EmitterDirect,   // a point on an emitter chosen by power, for the last vertex to connect to
};

// What a pixel sample's paths share: the scene, the sampler, the film position.
struct PathContext {
    const RenderScene* scene;
    Sampler* sampler;
    Vec2f pFilm;
    // Russian roulette starts at this many segments (Mitsuba's rr_depth).
    int rouletteDepth = 5;
};

class Path {
public:
    static constexpr int kCapacity = 64;

    explicit Path(const PathContext& context) : context_(&context) {}

    // Slots so far: reserved ones before sample(), sampled ones after (a sampling that fails —
    // a ray leaving a scene without environment, Russian roulette, a zero BSDF value — ends
    // the path there, and the failed slot is dropped).
    int64_t Size() const { return failed_ ? vertexCount_ : slotCount_; }
    // Reserves the next slot (nothing when the path is full).
    void Append(StrategyId strategy, int64_t x = 0, int64_t y = 0);
    // Samples the reserved slots in order.
    void Sample();

    const Vertex& operator[](int64_t i) const { return VertexAt(static_cast<int>(i)); }
    const Vertex& Back() const { return VertexAt(vertexCount_ - 1); }
    // Slots [i, j) (clamped to the path); memos stay valid for prefixes (i = 0).
    Path Slice(int64_t i, int64_t j) const;
    // Whether every reserved slot holds a vertex.
    bool Complete() const { return vertexCount_ == slotCount_ && slotCount_ > 0; }

    // The density of the whole path: the product of its slots' conditional densities.
    float Pdf() const;
    // The measurement contribution divided by the density (0 for an incomplete path).
    Rgb Contribution() const;
    Rgb Integrand() const { return Contribution() * Pdf(); }

    // The density that `strategy` would give vertex i given the vertices before it.
    float StrategyPdf(StrategyId strategy, int64_t i) const;
    StrategyId Strategy(int64_t i) const { return SlotAt(static_cast<int>(i)).strategy; }
    // The memoized density of sampled vertex i under its own strategy, and whether it is a
    // Dirac lobe's (which no other strategy can sample).
    float SlotPdf(int64_t i) const { return SlotAt(static_cast<int>(i)).pdf; }
    bool SlotDelta(int64_t i) const { return SlotAt(static_cast<int>(i)).delta; }
    int64_t SlotCount() const { return slotCount_; }

private:
    struct Slot {
        StrategyId strategy;
        bool delta; // sampled from a Dirac lobe: pdf is that lobe's discrete probability
        int64_t x, y;
        float pdf;
        Rgb beta; // throughput up to and including this slot's vertex
    };
    // Storage that constructing a path leaves untouched: a path's 64 slots would otherwise
    // be initialized on every Path() and Slice().
    template <class T>
    union Uninitialized {
        Uninitialized() {}
        T value;
    };

    Slot& SlotAt(int i) { return slots_[static_cast<size_t>(i)].value; }
    const Slot& SlotAt(int i) const { return slots_[static_cast<size_t>(i)].value; }
    Vertex& VertexAt(int i) { return vertices_[static_cast<size_t>(i)].value; }
    const Vertex& VertexAt(int i) const { return vertices_[static_cast<size_t>(i)].value; }

    bool SampleSlot(int i);
    bool SampleSensorPosition(int i);
    bool SampleSensorDirection(int i);
    bool SampleBsdfBounce(int i);
    bool SampleEmitterDirect(int i);
    // The vertex the ray from vertex `from` in direction `w` reaches, if any.
    bool Trace(int from, Vec3f w, Vertex* v) const;
    float RouletteProbability(int i) const;
    // StrategyPdf for a vertex i that exists, sampled or being sampled.
    float DensityAt(StrategyId strategy, int i) const;

    const PathContext* context_;
    int slotCount_ = 0, vertexCount_ = 0;
    bool failed_ = false;
    std::array<Uninitialized<Slot>, kCapacity> slots_;
    std::array<Uninitialized<Vertex>, kCapacity> vertices_;
};

// Why the strategies cannot render the scene (a material without a sampling strategy), empty
// when they can.
std::string UnsupportedScene(const RenderScene& scene, std::span<const StrategyId> strategies);

// A candidate of combine<h>(...): one of the paths and its MIS weight.
struct Combination {
    const Path* path;
    float weight;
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
    static constexpr int kMaxCandidates = 64;
    std::array<Combination, kMaxCandidates> items_;
    int count_ = 0;
};

} // namespace aether::rt
