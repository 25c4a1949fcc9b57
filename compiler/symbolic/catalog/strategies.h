// A catalogue of the standard sampling strategies of rendering, written as forward maps from
// uniforms through the engine's builders, with the parameter values their checks use. The
// sympy cross-check (tests/symbolic), the operation-count and accuracy tests and the
// derivation benchmark all take their strategies from here, so they measure the same maps.
#pragma once

#include "symbolic/context.h"
#include "symbolic/evaluate.h"
#include "symbolic/expr.h"

#include <string>
#include <vector>

namespace aether::symbolic::catalog {

struct Strategy {
    std::string name;
    Expr output;       // in u0, u1 (and u2) and the parameters of `bindings`
    Bindings bindings; // parameter values only
    int uniforms = 2;
};

// Every strategy of the catalogue, built in `ctx` (the same names on every call).
std::vector<Strategy> AllStrategies(Context& ctx);

// Parameter values shared by the catalogue (and restated by the sympy check).
inline constexpr double kBeckmannAlpha = 0.3;
inline constexpr double kGgxAlpha = 0.25;
inline constexpr double kEta = 0.7; // n1 / n2 of a refraction into a denser medium
inline constexpr double kConeCosMax = 0.8;
inline constexpr int kBlinnPhongExponent = 6;

} // namespace aether::symbolic::catalog
