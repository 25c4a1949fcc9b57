// The built-in functions and constants integrators use as values, in one table: the
// language's name, the number of arguments, how the result's type follows from the
// arguments', and the C++ the integrator back end writes for a call. Lowering finds a call's
// entry here by name (after sema resolved the name to the built-in); the back end prints the
// entry's spelling, so adding a built-in is one row.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string_view>

namespace aether::lower {

enum class BuiltinId : uint8_t {
    Pi,
    Rgb,  // rgb(v): grey
    Rgb3, // rgb(r, g, b)
    ToFloat,
    ToInt,
    Sqrt,
    Exp,
    Log,
    Sin,
    Cos,
    Tan,
    Abs,
    Min,
    Max,
    Pow,
};

// How a call's result type follows from its arguments'.
enum class BuiltinResult : uint8_t {
    Float,         // always float
    Int,           // always int
    Rgb,           // always rgb
    LikeArguments, // int where every argument is, float otherwise (abs, min, max)
};

struct IntegratorBuiltin {
    BuiltinId id;
    std::string_view name;
    int arity; // 0 for a constant
    BuiltinResult result;
    // The C++: a function or cast applied to the arguments ("std::sqrt",
    // "static_cast<float>"), or the whole value for a constant. Arguments of Rgb results are
    // converted to float first.
    std::string_view cpp;
};

std::span<const IntegratorBuiltin> IntegratorBuiltins();
const IntegratorBuiltin& BuiltinInfo(BuiltinId id);
// The entry of that name taking that many arguments (0: the constant), none if there is none.
std::optional<BuiltinId> FindIntegratorBuiltin(std::string_view name, int arity);

} // namespace aether::lower
