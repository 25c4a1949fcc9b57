#include "sema/builtins.h"

#include <array>

namespace aether::sema {

namespace {

using K = BuiltinKind;
using C = BuiltinContext;

constexpr std::array kBuiltins = {
    // Types.
    Builtin{"bool", K::Type, C::Anywhere},
    Builtin{"int", K::Type, C::Anywhere},
    Builtin{"float", K::Type, C::Anywhere},
    Builtin{"vec2", K::Type, C::Anywhere},
    Builtin{"vec3", K::Type, C::Anywhere},
    Builtin{"vec4", K::Type, C::Anywhere},
    Builtin{"mat3", K::Type, C::Anywhere},
    Builtin{"rgb", K::Type, C::Anywhere},
    Builtin{"Frame", K::Type, C::Anywhere},
    Builtin{"Vertex", K::Type, C::Anywhere},
    Builtin{"Path", K::Type, C::Anywhere},
    Builtin{"Scene", K::Type, C::Anywhere},
    Builtin{"Triangle", K::Type, C::Anywhere},
    Builtin{"Table1D", K::Type, C::Anywhere},
    Builtin{"Table2D", K::Type, C::Anywhere},
    // Constants.
    Builtin{"pi", K::Constant, C::Anywhere},
    // Math: scalars (and componentwise on vectors).
    Builtin{"abs", K::Function, C::Anywhere},
    Builtin{"sign", K::Function, C::Anywhere},
    Builtin{"min", K::Function, C::Anywhere},
    Builtin{"max", K::Function, C::Anywhere},
    Builtin{"clamp", K::Function, C::Anywhere},
    Builtin{"select", K::Function, C::Anywhere},
    Builtin{"sqrt", K::Function, C::Anywhere},
    Builtin{"pow", K::Function, C::Anywhere},
    Builtin{"exp", K::Function, C::Anywhere},
    Builtin{"log", K::Function, C::Anywhere},
    Builtin{"sin", K::Function, C::Anywhere},
    Builtin{"cos", K::Function, C::Anywhere},
    Builtin{"tan", K::Function, C::Anywhere},
    Builtin{"asin", K::Function, C::Anywhere},
    Builtin{"acos", K::Function, C::Anywhere},
    Builtin{"atan", K::Function, C::Anywhere},
    Builtin{"atan2", K::Function, C::Anywhere},
    // Math: vectors, matrices, frames, colours.
    Builtin{"dot", K::Function, C::Anywhere},
    Builtin{"cross", K::Function, C::Anywhere},
    Builtin{"length", K::Function, C::Anywhere},
    Builtin{"normalize", K::Function, C::Anywhere},
    Builtin{"transpose", K::Function, C::Anywhere},
    Builtin{"luminance", K::Function, C::Anywhere},
    // Sampling primitives.
    Builtin{"uniform", K::Function, C::Sampling},
    Builtin{"uniform2", K::Function, C::Sampling},
    Builtin{"uniform3", K::Function, C::Sampling},
    Builtin{"choose", K::Function, C::Sampling},
    Builtin{"require", K::Function, C::Sampling},
    // The integrator's environment.
    Builtin{"film", K::Global, C::Estimation},
    Builtin{"integrand", K::Function, C::Estimation},
    Builtin{"combine", K::Function, C::Estimation},
    Builtin{"conditional_pdf", K::Function, C::Estimation},
    Builtin{"project", K::Function, C::Estimation},
};

} // namespace

const Builtin* FindBuiltin(std::string_view name) {
    for (const Builtin& b : kBuiltins) {
        if (b.name == name) {
            return &b;
        }
    }
    return nullptr;
}

std::span<const Builtin> AllBuiltins() {
    return kBuiltins;
}

bool IsHeuristic(std::string_view name) {
    return name == "balance" || name == "power" || name == "cutoff" || name == "maximum";
}

} // namespace aether::sema
