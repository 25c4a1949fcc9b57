// The language's built-in names, from the one table of builtins.def: what each is, where it
// may be used, the signature rule that types it, and its C++ spelling in integrators. Semantic
// analysis resolves names to these; lowering and the back ends read the same entries.
#pragma once

#include <cstdint>
#include <span>
#include <string_view>

namespace aether::language {

enum class BuiltinId : uint8_t {
#define AETHER_BUILTIN(id, name, kind, context, signature, symbolic, cpp) id,
#include "language/builtins.def"
};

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

// How a call is typed: one rule per family of overloads (sema/builtin_calls.cpp).
enum class BuiltinSignature : uint8_t {
    NotCallable,
    Conversion,        // float(x), int(x)
    VectorConstructor, // vec2, vec3, vec4: numbers and vectors, or one number for all
    MatrixConstructor, // mat3: three vec3 columns
    RgbConstructor,    // rgb(grey) or rgb(r, g, b)
    FrameConstructor,  // Frame(normal)
    PathConstructor,   // Path()
    KeepsType,         // abs, sign: componentwise, ints stay ints
    UnaryMath,         // sqrt, exp, ...: componentwise, ints become floats
    BinaryMath,        // pow, atan2
    MinMax,
    Clamp,
    Select,
    DotOrCross,
    LengthOrNormalize,
    Transpose,
    Luminance,
    Uniform,
    Choose,
    Require,
    PathMeasure, // integrand(path), project(path)
    Combine,
    ConditionalPdf,
};

struct Builtin {
    BuiltinId id;
    std::string_view name;
    BuiltinKind kind;
    BuiltinContext context;
    BuiltinSignature signature;
    std::string_view cpp; // what integrators write for a call; empty where none
};

// The built-in called `name`, or null.
const Builtin* FindBuiltin(std::string_view name);
const Builtin& BuiltinInfo(BuiltinId id);
// Every built-in, for suggestions in diagnostics.
std::span<const Builtin> AllBuiltins();

// The MIS heuristics `combine<...>` accepts.
bool IsHeuristic(std::string_view name);

} // namespace aether::language
