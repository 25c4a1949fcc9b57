#include "lower/integrator_builtins.h"

#include <array>

namespace aether::lower {

namespace {

constexpr std::array<IntegratorBuiltin, 15> kBuiltins = {{
    {BuiltinId::Pi, "pi", 0, BuiltinResult::Float, "std::numbers::pi_v<float>"},
    {BuiltinId::Rgb, "rgb", 1, BuiltinResult::Rgb, "aether::rt::Rgb"},
    {BuiltinId::Rgb3, "rgb", 3, BuiltinResult::Rgb, "aether::rt::Rgb"},
    {BuiltinId::ToFloat, "float", 1, BuiltinResult::Float, "static_cast<float>"},
    {BuiltinId::ToInt, "int", 1, BuiltinResult::Int, "static_cast<int64_t>"},
    {BuiltinId::Sqrt, "sqrt", 1, BuiltinResult::Float, "std::sqrt"},
    {BuiltinId::Exp, "exp", 1, BuiltinResult::Float, "std::exp"},
    {BuiltinId::Log, "log", 1, BuiltinResult::Float, "std::log"},
    {BuiltinId::Sin, "sin", 1, BuiltinResult::Float, "std::sin"},
    {BuiltinId::Cos, "cos", 1, BuiltinResult::Float, "std::cos"},
    {BuiltinId::Tan, "tan", 1, BuiltinResult::Float, "std::tan"},
    {BuiltinId::Abs, "abs", 1, BuiltinResult::LikeArguments, "std::abs"},
    {BuiltinId::Min, "min", 2, BuiltinResult::LikeArguments, "std::min"},
    {BuiltinId::Max, "max", 2, BuiltinResult::LikeArguments, "std::max"},
    {BuiltinId::Pow, "pow", 2, BuiltinResult::Float, "std::pow"},
}};

} // namespace

std::span<const IntegratorBuiltin> IntegratorBuiltins() {
    return kBuiltins;
}

const IntegratorBuiltin& BuiltinInfo(BuiltinId id) {
    return kBuiltins[static_cast<size_t>(id)];
}

std::optional<BuiltinId> FindIntegratorBuiltin(std::string_view name, int arity) {
    for (const IntegratorBuiltin& b : kBuiltins) {
        if (b.name == name && b.arity == arity) {
            return b.id;
        }
    }
    return std::nullopt;
}

} // namespace aether::lower
