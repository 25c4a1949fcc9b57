#include "integrator/path.h"

#include "emitter/area.h"
#include "emitter/point.h"
#include "integrator/bsdf_sampling.h"
#include "math/sampling.h"
#include "raycast/visibility.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <numbers>
#include <optional>
#include <utility>

namespace aether::rt {

namespace {

constexpr float kPi = std::numbers::pi_v<float>;

// A point on the sphere's part visible from p, through the cone of directions it subtends
// there (uniform in that solid angle, as pbrt-v4 samples sphere lights), with its density per
// unit area of the sphere; none when p lies inside the sphere, which the caller then samples
// uniformly in area.
struct SpherePoint {
    Vec3f n; // outward unit normal at the point
    float pdf;
};

// The cosine of the cone's half angle; -1 for p inside the sphere or on it (within 1e-4 of the
// radius squared, since a point computed on the sphere may round to either side of it, and
// just outside, the cone is a hemisphere whose nearest hit is p itself).
float SphereConeCos(const Sphere& sphere, Vec3f p) {
    const float d2 = LengthSquared(sphere.center - p);
    const float r2 = sphere.radius * sphere.radius;
    return d2 > r2 * (1 + 1e-4f) ? std::sqrt(std::max(0.0f, 1 - r2 / d2)) : -1.0f;
}

std::optional<SpherePoint> SampleSphereCone(const Sphere& sphere, Vec3f p, Vec2f u) {
    const float cosMax = SphereConeCos(sphere, p);
    if (cosMax < 0) {
        return std::nullopt;
    }
    const Vec3f axis = Normalize(sphere.center - p);
    const float cosTheta = 1 - u.x * (1 - cosMax);
    const float sinTheta = std::sqrt(std::max(0.0f, 1 - cosTheta * cosTheta));
    const float phi = 2 * kPi * u.y;
    const Frame frame = Frame::FromZ(axis);
    const Vec3f w = frame.ToWorld({sinTheta * std::cos(phi), sinTheta * std::sin(phi), cosTheta});
    // The nearer intersection of the ray p + t w with the sphere, in the form that keeps its
    // accuracy for small spheres far away (pbrt-v4's).
    const Vec3f oc = p - sphere.center;
    const float b = Dot(oc, w);
    const Vec3f perpendicular = oc - w * b;
    const float h = sphere.radius * sphere.radius - LengthSquared(perpendicular);
    const float t = -b - std::sqrt(std::max(0.0f, h));
    const Vec3f n = Normalize(oc + w * t);
    const float cosLight = std::abs(Dot(n, w));
    const float solidAngle = 2 * kPi * (1 - cosMax);
    return SpherePoint{n, cosLight / (solidAngle * t * t)};
}

// The same density at a given point x of the sphere, seen from p (0 where the cone does not
// reach, i.e. the part of the sphere hidden from p).
float SphereConePdf(const Sphere& sphere, Vec3f p, Vec3f x, Vec3f n) {
    const float cosMax = SphereConeCos(sphere, p);
    const Vec3f d = x - p;
    const float d2 = LengthSquared(d);
    if (!(d2 > 0)) {
        return 0;
    }
    const float cosLight = -Dot(n, d) / std::sqrt(d2);
    if (cosLight <= 0) {
        return 0;
    }
    return cosLight / (2 * kPi * (1 - cosMax) * d2);
}

// A surface vertex from a record built elsewhere (a sphere emitter's point, which is rare:
// rays and triangle samples write their records in place).
void SetSurfaceVertex(Vertex& v, const SurfaceHit& hit, Vec3f p) {
    static_cast<SurfaceRecord&>(v) = hit;
    v.kind = Vertex::Kind::Surface;
    v.p = p;
}

Vertex EnvironmentVertex(Vec3f w) {
    Vertex v;
    v.kind = Vertex::Kind::Environment;
    v.p = w;
    v.ng = {};
    v.shading = Frame::FromZ(w);
    v.uv = {};
    v.material = v.emitter = v.shape = -1;
    v.primitive = 0;
    return v;
}

// The direction from vertex a to vertex b and, for a surface b, the Jacobian |cos θb| / d² from
// solid angle at a to area at b (1 for an environment b, whose measure is solid angle).
inline Vec3f Towards(const Vertex& a, const Vertex& b, float* jacobian) {
    if (b.kind == Vertex::Kind::Environment) {
        *jacobian = 1;
        return b.p;
    }
    const Vec3f d = b.p - a.p;
    const float dist2 = LengthSquared(d);
    if (!(dist2 > 0)) {
        *jacobian = 0;
        return {0, 0, 1};
    }
    const Vec3f w = d / std::sqrt(dist2);
    *jacobian = LengthSquared(b.ng) > 0 ? AbsDot(b.ng, w) / dist2 : 1 / dist2;
    return w;
}

// The unit direction from vertex b back towards the vertex a before it: -Towards(a, b), in
// the same arithmetic (what sampling memoizes as a vertex's wo, so both agree bit for bit).
Vec3f Backwards(const Vertex& a, const Vertex& b) {
    float jacobian = 0;
    return -Towards(a, b, &jacobian);
}

// Radiance the vertex emits in the unit direction wo.
Rgb EmittedTowards(const RenderScene& scene, const Vertex& v, Vec3f wo) {
    if (v.kind == Vertex::Kind::Environment) {
        return EnvironmentLe(scene.emitters, v.p);
    }
    if (v.kind != Vertex::Kind::Surface || v.emitter < 0) {
        return Rgb(0);
    }
    const Emitter& e = scene.emitters[static_cast<size_t>(v.emitter)];
    if (const auto* point = std::get_if<PointEmitter>(&e)) {
        return point->Intensity();
    }
    const auto* area = std::get_if<AreaEmitter>(&e);
    return area ? area->L(v.ng, wo) : Rgb(0);
}

// beta times the radiance vertex v emits in the unit direction wo (most vertices a BSDF bounce
// finds emit nothing: decided before the radiance is looked up).
Rgb Contributed(const RenderScene& scene, const Vertex& v, const Rgb& beta, Vec3f wo) {
    const bool emits = v.kind == Vertex::Kind::Environment || v.emitter >= 0;
    if (!emits || beta.IsBlack()) {
        return Rgb(0);
    }
    return beta * EmittedTowards(scene, v, wo);
}

// The bounce density per unit area (or solid angle, jacobian 1) of the direction wi at a vertex
// whose BSDF and direction back along the path are bsdf and wo (shading frame), after Russian
// roulette went on with probability q: one expression for every place that forms it, since
// MIS needs them to agree bit for bit.
inline float BounceDensityFrom(const Bsdf& bsdf, Vec3f wo, Vec3f wi, float q, float jacobian) {
    return q * BsdfDirectionPdf(bsdf, wo, wi) * jacobian;
}

// The surface the ray from p (on a surface of geometric normal ng; 0 for none) in the unit
// direction w reaches first, as a surface vertex; the origin moves off p's surface.
bool CastRay(const RenderScene& scene, Vec3f p, Vec3f ng, Vec3f w, Vertex* v) {
    if (!scene.raycaster.Intersect({OffsetRayOrigin(p, PointError(p), ng, w), w}, v, &v->p)) {
        return false;
    }
    v->kind = Vertex::Kind::Surface;
    return true;
}

// The vertex at infinity in direction w, where the scene has an environment to reach.
bool EnvironmentAt(const RenderScene& scene, Vec3f w, Vertex* v) {
    if (scene.emitterTable.Environments().empty()) {
        return false;
    }
    *v = EnvironmentVertex(w);
    return true;
}

bool Connectable(const Vertex& v) {
    return v.kind == Vertex::Kind::Surface && v.material >= 0;
}

} // namespace

PathNode* PathArena::AddBlock() {
    if (count_ >= kBlock * static_cast<int32_t>(1 + overflow_.size())) {
        overflow_.push_back(std::make_unique<Block>());
    }
    const int32_t i = count_++;
    return &(*overflow_[static_cast<size_t>(i / kBlock - 1)])[static_cast<size_t>(i % kBlock)]
                .value;
}

void Path::CopySlots(const Path& from, int begin, int end, int at) {
    // Shared slots from the other path's source, own ones from its own (memmove: a path may be
    // assigned a view of itself).
    const int shared = std::clamp(from.sharedCount_, begin, end);
    if (shared > begin) {
        std::memmove(static_cast<void*>(slots_.data() + at), from.shared_ + begin,
                     static_cast<size_t>(shared - begin) * sizeof(slots_[0]));
    }
    std::memmove(static_cast<void*>(slots_.data() + at + (shared - begin)),
                 from.slots_.data() + shared,
                 static_cast<size_t>(end - shared) * sizeof(slots_[0]));
}

void Path::CopyFrom(const Path& other) {
    slotCount_ = other.slotCount_;
    vertexCount_ = other.vertexCount_;
    failed_ = other.failed_;
    joined_ = other.joined_;
    CopySlots(other, 0, other.slotCount_, 0);
    shared_ = nullptr;
    sharedCount_ = 0;
}

uint64_t Path::SlotsDifferingFrom(const Path& other) const {
    const int shared = std::min(slotCount_, other.slotCount_);
    uint64_t differ = 0;
    for (int k = 0; k < shared; ++k) {
        if (SlotAt(k).strategy != other.SlotAt(k).strategy) {
            differ |= uint64_t{1} << k;
        }
    }
    for (int k = shared; k < std::max(slotCount_, other.slotCount_); ++k) {
        differ |= uint64_t{1} << k;
    }
    return differ;
}

void Path::Sample() {
    PathArena& arena = *context_->arena;
    while (!failed_ && vertexCount_ < slotCount_) {
        const int i = vertexCount_;
        PathNode& node = *arena.Add();
        Slot& slot = OwnSlot(i); // i >= vertexCount_ >= sharedCount_
        node.strategy = slot.strategy;
        node.pdfPending = false;
        node.delta = false;
        node.hasAlternative = false;
        node.contribution = Rgb(0);
        node.previous = i > 0 ? std::as_const(*this).SlotAt(i - 1).node : nullptr;
        // Linked before sampling: densities evaluated on the way read the vertex through it.
        slot.node = &node;
        if (SampleSlot(i, node)) {
            ++vertexCount_;
        } else {
            slot.node = nullptr;
            arena.RemoveLast();
            failed_ = true;
        }
    }
}

float Path::Pdf() const {
    if (joined_) {
        ThrowJoined(joined_, "pdf()");
    }
    float pdf = 1;
    for (int k = 0; k < vertexCount_; ++k) {
        pdf *= NodePdf(NodeAt(k));
    }
    return Complete() ? pdf : 0.0f;
}

void ThrowPathFull(const char* where) {
    throw IntegratorError(where, "append to a full path (a path holds at most "
                                     + std::to_string(Path::kCapacity) + " vertices)");
}

void ThrowJoined(const char* where, const char* operation) {
    throw IntegratorError(where, std::string(operation)
                                     + " of a joined path (concat, reverse) is not available yet: "
                                       "the densities of reversed strategies are not derived");
}

Path Path::Concat(const Path& other, const char* where) const {
    if ((!failed_ && vertexCount_ < slotCount_)
        || (!other.failed_ && other.vertexCount_ < other.slotCount_)) {
        throw IntegratorError(where, "concat of a path with slots not sampled yet");
    }
    if (vertexCount_ + other.vertexCount_ > kCapacity) {
        throw IntegratorError(where, "concat of paths longer together than a path holds ("
                                         + std::to_string(kCapacity) + " vertices)");
    }
    Path p(*context_);
    p.CopySlots(*this, 0, vertexCount_, 0);
    p.CopySlots(other, 0, other.vertexCount_, vertexCount_);
    p.slotCount_ = p.vertexCount_ = vertexCount_ + other.vertexCount_;
    // Pieces of one sampled path put back in order (cam.slice(0, k).concat(cam.slice(k, n)))
    // are that path's prefix again, with all it has; anything else is joined.
    bool sampledOrder = !joined_ && !other.joined_;
    for (int i = 0; sampledOrder && i < p.vertexCount_; ++i) {
        sampledOrder = p.NodeAt(i).previous == (i == 0 ? nullptr : p.SlotAt(i - 1).node);
    }
    p.joined_ = sampledOrder ? nullptr : where;
    return p;
}

Path Path::Reverse(const char* where) const {
    if (!failed_ && vertexCount_ < slotCount_) {
        throw IntegratorError(where, "reverse of a path with slots not sampled yet");
    }
    Path p(*context_);
    for (int i = 0; i < vertexCount_; ++i) {
        p.OwnSlot(i) = SlotAt(vertexCount_ - 1 - i);
    }
    p.slotCount_ = p.vertexCount_ = vertexCount_;
    p.joined_ = where;
    return p;
}

void ThrowInterrupted() {
    throw RenderInterrupted{};
}

Vec2f Path::FilmPosition() const {
    constexpr float kNone = std::numeric_limits<float>::quiet_NaN();
    if (vertexCount_ < 2 || VertexAt(0).kind != Vertex::Kind::Sensor) {
        return {kNone, kNone};
    }
    const Slot& slot = SlotAt(1);
    if (slot.strategy == StrategyId::SensorDirection) {
        // The raster position SampleSensorDirection sampled through, exactly.
        return {static_cast<float>(slot.x) + (context_->pFilm.x - std::floor(context_->pFilm.x)),
                static_cast<float>(slot.y) + (context_->pFilm.y - std::floor(context_->pFilm.y))};
    }
    if (VertexAt(1).kind != Vertex::Kind::Surface) {
        return {kNone, kNone};
    }
    const std::optional<Vec2f> raster =
        context_->scene->camera.RasterPosition(VertexAt(1).p, VertexAt(0).p);
    return raster ? *raster : Vec2f{kNone, kNone};
}

Rgb Path::ContributionWithoutMemo() const {
    const int i = vertexCount_ - 1;
    const PathNode& last = NodeAt(i);
    return Contributed(*context_->scene, last.vertex, last.beta, Wo(last, i));
}

inline Vec3f Path::Wo(const PathNode& node, int i) const {
    return node.previous == SlotAt(i - 1).node ? node.wo : Backwards(VertexAt(i - 1), node.vertex);
}

inline bool Path::SampleSlot(int i, PathNode& node) {
    switch (node.strategy) {
    case StrategyId::SensorPosition:
        return SampleSensorPosition(i, node);
    case StrategyId::SensorDirection:
        return SampleSensorDirection(i, node);
    case StrategyId::BsdfBounce:
        return SampleBsdfBounce(i, node);
    case StrategyId::EmitterDirect:
        return SampleEmitterDirect(i, node);
    default:
        return SampleGenerated(i, node);
    }
}

bool Path::SampleSensorPosition(int i, PathNode& node) {
    if (i != 0) {
        return false;
    }
    const ThinLensCamera& camera = context_->scene->camera;
    const Vec2f u = camera.ApertureRadius() > 0 ? context_->sampler->Get2D() : Vec2f{0.5f, 0.5f};
    Vertex& v = node.vertex;
    v.kind = Vertex::Kind::Sensor;
    v.p = camera.SampleLens(u);
    v.ng = camera.Forward();
    v.shading = camera.LensFrame();
    v.uv = u;
    v.material = v.emitter = v.shape = -1;
    v.primitive = 0;
    node.wo = {};
    node.pdf = 1;
    node.beta = Rgb(1);
    return true;
}

bool Path::SampleSensorDirection(int i, PathNode& node) {
    if (i != 1 || VertexAt(0).kind != Vertex::Kind::Sensor) {
        return false;
    }
    const Slot& slot = SlotAt(1);
    const Vec2f jitter{context_->pFilm.x - std::floor(context_->pFilm.x),
                       context_->pFilm.y - std::floor(context_->pFilm.y)};
    const Vec2f raster{static_cast<float>(slot.x) + jitter.x,
                       static_cast<float>(slot.y) + jitter.y};
    const CameraRay ray = context_->scene->camera.GenerateRay(raster, VertexAt(0).uv);
    Vertex& v = node.vertex;
    if (context_->scene->raycaster.Intersect({ray.o, ray.d, ray.tMin, ray.tMax}, &v, &v.p)) {
        v.kind = Vertex::Kind::Surface;
        node.wo = Backwards(VertexAt(0), node.vertex);
    } else if (!context_->scene->emitterTable.Environments().empty()) {
        node.vertex = EnvironmentVertex(ray.d);
        node.wo = Backwards(VertexAt(0), node.vertex);
    } else {
        return false;
    }
    node.pdf = 1;
    node.beta = Rgb(1);
    node.contribution = Contributed(*context_->scene, node.vertex, node.beta, node.wo);
    return true;
}

bool Path::Trace(int from, Vec3f w, Vertex* v) const {
    const Vertex& a = VertexAt(from);
    return CastRay(*context_->scene, a.p, a.ng, w, v) || EnvironmentAt(*context_->scene, w, v);
}

inline float Path::RouletteProbability(int i, const PathNode& before) const {
    if (i - 1 < context_->rouletteDepth) {
        return 1;
    }
    const Rgb& beta = before.beta;
    return std::min(0.95f, std::max({beta.r, beta.g, beta.b}));
}

inline const Bsdf& Path::BsdfAt(const Vertex& v, BsdfScratch& scratch) const {
    return context_->scene->materials[static_cast<size_t>(v.material)].AtOrShared(v.uv, scratch);
}

inline Vec3f Path::WoLocal(const PathNode& node, int i) const {
    return node.vertex.shading.ToLocal(Wo(node, i));
}

float Path::BounceDensity(int i, const Vertex& target) const {
    const PathNode& before = NodeAt(i - 1);
    const Vertex& v = before.vertex;
    float jacobian = 0;
    const Vec3f w = Towards(v, target, &jacobian);
    if (!(jacobian > 0)) {
        return 0;
    }
    BsdfScratch scratch;
    return BounceDensityFrom(BsdfAt(v, scratch), WoLocal(before, i - 1), v.shading.ToLocal(w),
                             RouletteProbability(i, before), jacobian);
}

// The node of slot i - 1 where the strategies after the camera extend the path from it: a
// vertex that scatters (its BSDF gives the throughput), from the third slot on.
const PathNode* Path::ScatteringPredecessor(int i, const PathNode& node) {
    return i >= 2 && Connectable(node.previous->vertex) ? node.previous : nullptr;
}

bool Path::SampleBsdfBounce(int i, PathNode& node) {
    const PathNode* scatterer = ScatteringPredecessor(i, node);
    if (!scatterer) {
        return false;
    }
    const PathNode& before = *scatterer; // the node of slot i - 1
    const Vertex& v = before.vertex;
    const float q = RouletteProbability(i, before);
    if (q < 1 && !(context_->sampler->Get1D() < q)) {
        return false;
    }
    BsdfScratch scratch;
    const Bsdf& bsdf = BsdfAt(v, scratch);
    const Vec3f wo = WoLocal(before, i - 1);
    const float uc = context_->sampler->Get1D();
    const std::optional<BsdfSample> s =
        SampleBsdfDirection(bsdf, wo, uc, context_->sampler->Get2D());
    if (!s || !(s->pdf > 0) || s->weight.IsBlack()) {
        return false;
    }
    if (!Trace(i - 1, v.shading.ToWorld(s->wi), &node.vertex)) {
        return false;
    }
    const Vertex& next = node.vertex;
    float jacobian = 0;
    const Vec3f w = Towards(v, next, &jacobian);
    if (!(jacobian > 0)) {
        return false;
    }
    node.wo = -w; // Backwards(v, next)
    node.delta = s->delta;
    // The memoized density is the one StrategyPdf gives at the vertex (the direction from the
    // vertices, not the sampled one the ray left the offset origin in), so that a candidate's
    // own density and another's evaluation of it agree; the throughput keeps the sample's own
    // weight, which is what makes the estimate unbiased. It is left pending where the previous
    // node's memoized wo is the one used here (PendingPdf then repeats this expression); a
    // pending density that turns out 0 gives its path MIS weight 0 (Combinations), as the
    // sampling would have failed.
    if (s->delta) {
        node.pdf = q * s->pdf;
    } else if (before.previous == SlotAt(i - 2).node) {
        node.pdfPending = true;
        node.rouletteProbability = q;
        node.jacobian = jacobian;
    } else {
        node.pdf = BounceDensityFrom(bsdf, wo, v.shading.ToLocal(w), q, jacobian);
        if (!(node.pdf > 0)) {
            return false;
        }
    }
    node.beta = before.beta * s->weight * (1 / q);
    node.contribution = Contributed(*context_->scene, next, node.beta, node.wo);
    return true;
}

bool Path::SampleEmitterDirect(int i, PathNode& node) {
    const PathNode* scatterer = ScatteringPredecessor(i, node);
    if (!scatterer) {
        return false;
    }
    const PathNode& before = *scatterer; // the node of slot i - 1
    const Vertex& v = before.vertex;
    const RenderScene& scene = *context_->scene;
    float pmf = 0;
    const std::optional<int> entry = scene.emitterTable.Sample(context_->sampler->Get1D(), &pmf);
    const Vec2f u = context_->sampler->Get2D();
    if (!entry || !(pmf > 0)) {
        return false;
    }
    const EmissivePrimitive& e = scene.emitterTable.Entry(*entry);
    Vertex& next = node.vertex;
    float pdf = 0;
    bool evaluated = false; // pdf is the one DensityAt gives
    if (e.point) {
        const auto& light = std::get<PointEmitter>(scene.emitters[static_cast<size_t>(e.emitter)]);
        next = EnvironmentVertex({0, 0, 1});
        next.kind = Vertex::Kind::Surface;
        next.p = light.Position();
        next.ng = {};
        next.emitter = e.emitter;
        pdf = pmf;
        node.delta = true;
    } else if (e.shape < 0) {
        float pdfDirection = 0;
        next = EnvironmentVertex(
            scene.environments[static_cast<size_t>(e.emitter)]->Sample(u, &pdfDirection));
        pdf = pmf * pdfDirection;
    } else if (e.sphere) {
        const Sphere sphere = *scene.raycaster.SphereShape(e.shape);
        const Vec3f from = v.p;
        const std::optional<SpherePoint> cone = SampleSphereCone(sphere, from, u);
        const Vec3f n = cone ? cone->n : SampleUniformSphere(u);
        SetSurfaceVertex(next, scene.raycaster.SphereSurface(e.shape, n),
                         sphere.center + n * sphere.radius);
        pdf = pmf * (cone ? cone->pdf : 1 / e.area);
    } else {
        // Uniform in area: the square root folds the unit square onto the triangle.
        const float s = std::sqrt(u.x);
        const float b1 = 1 - s, b2 = u.y * s;
        next.p = scene.raycaster.TriangleSurface(e.shape, e.primitive, b1, b2, &next);
        next.kind = Vertex::Kind::Surface;
        // AreaDensity(shape, primitive), which DensityAt evaluates, from what is at hand.
        pdf = e.area > 0 ? pmf / e.area : 0.0f;
        evaluated = true;
    }
    if (!(pdf > 0)) {
        return false;
    }
    // As for the bounce: the density StrategyPdf gives at the point, which for an environment
    // sums over every environment emitter that could have produced the direction.
    node.pdf = node.delta || evaluated ? pdf : DensityAt(StrategyId::EmitterDirect, i);
    node.beta = Rgb(0);
    if (!(node.pdf > 0)) {
        return false;
    }
    float jacobian = 0;
    const Vec3f w = Towards(v, next, &jacobian);
    node.wo = -w; // Backwards(v, next)
    BsdfScratch scratch;
    const Bsdf& bsdf = BsdfAt(v, scratch);
    const Vec3f wo = WoLocal(before, i - 1);
    const Vec3f wi = v.shading.ToLocal(w);
    const Rgb beta = before.beta * bsdf.Eval(wo, wi) * (std::abs(wi.z) * jacobian / node.pdf);
    // The segment was not found by a ray: its visibility is part of the integrand, tested only
    // where the rest of the contribution is not 0.
    if (beta.IsBlack()) {
        return true;
    }
    const Rgb le = EmittedTowards(scene, next, node.wo);
    if (le.IsBlack()) {
        return true;
    }
    const bool visible =
        next.kind == Vertex::Kind::Environment
            ? !scene.raycaster.Occluded({OffsetRayOrigin(v.p, PointError(v.p), v.ng, w), w})
            : Unoccluded(scene.raycaster, v.p, v.ng, next.p, next.ng);
    if (!visible) {
        return true;
    }
    node.beta = beta;
    node.contribution = beta * le;
    // The bounce density of the same vertex, which MIS compares this one with (where the
    // contribution is 0, no weight is asked for, and DensityAt would give it): a point light
    // has none (no direction reaches it), as DensityAt says.
    node.hasAlternative = true;
    node.alternative = StrategyId::BsdfBounce;
    node.alternativePdf =
        node.delta || !(jacobian > 0)
            ? 0.0f
            : BounceDensityFrom(bsdf, wo, wi, RouletteProbability(i, before), jacobian);
    return true;
}

// A strategy of the language extends a path from a vertex that scatters (the throughput needs
// its BSDF). Its vertex is where its ray cast ends (the compiler accepts no other), so it is
// visible from the one before: no shadow ray.
bool Path::SampleGenerated(int i, PathNode& node) {
    const PathNode* scatterer = ScatteringPredecessor(i, node);
    if (!scatterer) {
        return false;
    }
    const PathNode& before = *scatterer; // the node of slot i - 1
    const Vertex& v = before.vertex;
    float pdf = 0;
    if (!Generated(node.strategy).sample({context_, &v, i, before.beta}, &node.vertex, &pdf)
        || !(pdf > 0)) {
        return false;
    }
    float jacobian = 0;
    const Vec3f w = Towards(v, node.vertex, &jacobian);
    if (!(jacobian > 0)) {
        return false;
    }
    node.wo = -w; // Backwards(v, next)
    node.pdf = pdf;
    // f |cos θ| |cos θ'| / d² over the density per unit area.
    BsdfScratch scratch;
    const Vec3f wi = v.shading.ToLocal(w);
    node.beta = before.beta * BsdfAt(v, scratch).Eval(WoLocal(before, i - 1), wi)
                * (std::abs(wi.z) * jacobian / pdf);
    node.contribution = Contributed(*context_->scene, node.vertex, node.beta, node.wo);
    return true;
}

bool IntersectScene(const VertexSampling& s, Vec3f o, Vec3f d, Vertex* hit) {
    // Off the surface of the vertex it leaves (an origin elsewhere has no surface to leave).
    const bool fromBack = s.back && o == s.back->p;
    return CastRay(*s.context->scene, o, fromBack ? s.back->ng : Vec3f{}, d, hit);
}

bool EnvironmentInDirection(const VertexSampling& s, Vec3f d, Vertex* v) {
    return EnvironmentAt(*s.context->scene, d, v);
}

float Path::PendingPdf(const PathNode& node) const {
    // SampleBsdfBounce's expression, from the same values: the previous node's BSDF and wo,
    // the direction towards this vertex (-wo, bit for bit), q and the Jacobian it kept.
    const PathNode& before = *node.previous;
    const Frame& frame = before.vertex.shading;
    BsdfScratch scratch;
    node.pdf = BounceDensityFrom(BsdfAt(before.vertex, scratch), frame.ToLocal(before.wo),
                                 frame.ToLocal(-node.wo), node.rouletteProbability, node.jacobian);
    node.pdfPending = false;
    return node.pdf;
}

float Path::StrategyPdf(StrategyId strategy, int64_t index) const {
    if (joined_) {
        ThrowJoined(joined_, "a strategy's density");
    }
    const int i = static_cast<int>(index);
    return i >= 0 && i < vertexCount_ ? DensityAt(strategy, i) : 0.0f;
}

float Path::DensityAt(StrategyId strategy, int i) const {
    const Vertex& target = VertexAt(i);
    switch (strategy) {
    case StrategyId::SensorPosition:
        return i == 0 && target.kind == Vertex::Kind::Sensor ? 1.0f : 0.0f;
    case StrategyId::SensorDirection:
        return i == 1 && target.kind != Vertex::Kind::Sensor ? 1.0f : 0.0f;
    case StrategyId::BsdfBounce: {
        // No direction reaches a sensor or a point light (a surface vertex without shape).
        if (i < 2 || !Connectable(VertexAt(i - 1)) || target.kind == Vertex::Kind::Sensor
            || (target.kind == Vertex::Kind::Surface && target.shape < 0)) {
            return 0;
        }
        return BounceDensity(i, target);
    }
    case StrategyId::EmitterDirect: {
        if (i < 2 || !Connectable(VertexAt(i - 1))) {
            return 0;
        }
        const EmitterTable& table = context_->scene->emitterTable;
        if (target.kind == Vertex::Kind::Environment) {
            float pdf = 0;
            for (int entry : table.Environments()) {
                const int emitter = table.Entry(entry).emitter;
                pdf += table.EnvironmentPMF(emitter)
                       * context_->scene->environments[static_cast<size_t>(emitter)]->Pdf(target.p);
            }
            return pdf;
        }
        if (target.kind != Vertex::Kind::Surface || target.emitter < 0 || target.shape < 0) {
            return 0;
        }
        if (const std::optional<Sphere> sphere =
                context_->scene->raycaster.SphereShape(target.shape)) {
            const Vec3f from = VertexAt(i - 1).p;
            if (SphereConeCos(*sphere, from) >= 0) {
                const Vec3f n = Normalize(target.p - sphere->center);
                return table.ShapePMF(target.shape, 0) * SphereConePdf(*sphere, from, target.p, n);
            }
        }
        return table.AreaDensity(target.shape, target.primitive);
    }
    default:
        // As SampleGenerated: after a vertex that scatters, a point on a shape or at
        // infinity.
        if (i < 2 || !Connectable(VertexAt(i - 1)) || target.kind == Vertex::Kind::Sensor
            || (target.kind == Vertex::Kind::Surface && target.shape < 0)) {
            return 0;
        }
        return Generated(strategy).pdf({context_, &VertexAt(i - 1), i, NodeAt(i - 1).beta}, target);
    }
}

} // namespace aether::rt
