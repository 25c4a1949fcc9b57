// What the tests of generated code share: the tolerances of the precision the library was
// generated in, the binding of one strategy's generated functions, and running every check.
#pragma once

#include "direction_checks.h"
#include "generated_adapters.h"
#include "hemisphere.h" // any generated header declares Float, Vec2 and Vec3
#include "planar_checks.h"
#include "require.h"

#include <functional>
#include <string>
#include <type_traits>
#include <utility>

namespace aether::stats::generated {

namespace g = aeth::generated;
inline constexpr bool kDouble = std::is_same_v<g::Float, double>;

// The generated Sample/PDF/Invert/PDFOnSupport of strategy NAME, its parameters (after u or
// x) bound by the lambdas' captures.
#define AETHER_BIND(NS, NAME, ...)                                                                 \
    [=](NS::Vec2 u) { return NS::Sample##NAME(u __VA_OPT__(, ) __VA_ARGS__); },                    \
        [=](auto x) { return NS::NAME##PDF(x __VA_OPT__(, ) __VA_ARGS__); },                       \
        [=](auto x, NS::Vec2* u) { return NS::Invert##NAME(x, __VA_ARGS__ __VA_OPT__(, ) u); },    \
        [=](auto x) { return NS::NAME##PDFOnSupport(x __VA_OPT__(, ) __VA_ARGS__); }

// One strategy as the harness's direction, planar or area strategy.
#define AETHER_DIRECTION(NS, NAME, ...)                                                            \
    ::aether::stats::generated::Direction<NS::Float, NS::Vec2, NS::Vec3>(                          \
        #NS " " #NAME, AETHER_BIND(NS, NAME __VA_OPT__(, ) __VA_ARGS__))
#define AETHER_PLANAR(NS, NAME, ...)                                                               \
    ::aether::stats::generated::Planar<NS::Float, NS::Vec2>(                                       \
        #NS " " #NAME, AETHER_BIND(NS, NAME __VA_OPT__(, ) __VA_ARGS__))
#define AETHER_AREA(NS, NAME, ...)                                                                 \
    ::aether::stats::generated::Area<NS::Float, NS::Vec2, NS::Vec3>(                               \
        #NS " " #NAME, AETHER_BIND(NS, NAME __VA_OPT__(, ) __VA_ARGS__))

template <class S>
S Named(S strategy, const std::string& parameters) {
    strategy.name += " " + parameters;
    return strategy;
}

inline g::Vec3 ToGenerated(Vec3d v) {
    return {g::Float(v.x), g::Float(v.y), g::Float(v.z)};
}

// Float code: the harness's default (float) tolerances; double code: its double ones.
inline DirectionCheckOptions Options(uint64_t seed, std::function<bool(Vec3d)> support = {}) {
    DirectionCheckOptions o = kDouble ? DoublePrecision() : DirectionCheckOptions{};
    o.seed = seed;
    o.inSupport = std::move(support);
    return o;
}
inline PlanarCheckOptions PlanarOptions(uint64_t seed) {
    PlanarCheckOptions o = kDouble ? PlanarDoublePrecision() : PlanarCheckOptions{};
    o.seed = seed;
    return o;
}

inline void RequireAll(const DirectionStrategy& s, const DirectionCheckOptions& o,
                       const std::function<double(Vec3d)>& closedForm) {
    for (const CheckResult& r : RunDirectionChecks(s, o))
        AETHER_CHECK_PASSES(r);
    if (closedForm)
        AETHER_CHECK_PASSES(CheckClosedForm(s, closedForm, o));
}
inline void RequireAll(const PlanarStrategy& s, const PlanarRegion& region,
                       const PlanarCheckOptions& o,
                       const std::function<double(Vec2d)>& closedForm) {
    for (const CheckResult& r : RunPlanarChecks(s, region, o))
        AETHER_CHECK_PASSES(r);
    AETHER_CHECK_PASSES(CheckClosedForm(s, region, closedForm, o));
}

inline bool Upper(Vec3d x) {
    return x.z >= 0;
}

} // namespace aether::stats::generated
