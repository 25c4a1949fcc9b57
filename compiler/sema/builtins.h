// The names every module sees without importing anything: the built-in types, math
// functions, sampling primitives and the integrator's environment (docs/language.md).
#pragma once

#include <cstdint>
#include <span>
#include <string_view>

namespace aether::sema {

enum class BuiltinKind : uint8_t {
    Type,     // vec3, Path, ...
    Function, // sqrt, dot, combine, ...
    Constant, // pi
    Global,   // film: an object of the integrator's environment
};

// Where a built-in may be used. Sampling primitives draw random numbers, so they belong to
// strategies and mutations, whose densities the compiler derives; the film and the integrand
// belong to integrators.
enum class BuiltinContext : uint8_t {
    Anywhere,
    Sampling,   // strategies and mutations: uniform(), choose()
    Estimation, // integrators and the functions they call: film, integrand, combine
};

struct Builtin {
    std::string_view name;
    BuiltinKind kind;
    BuiltinContext context;
};

// The built-in called `name`, or null.
const Builtin* FindBuiltin(std::string_view name);
// Every built-in, for suggestions in diagnostics.
std::span<const Builtin> AllBuiltins();

// The MIS heuristics `combine<...>` accepts.
bool IsHeuristic(std::string_view name);

} // namespace aether::sema
