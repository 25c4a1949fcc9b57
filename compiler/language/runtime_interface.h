// The runtime's types as the language sees them (runtime_interface.def): their fields and
// methods, with the types of their values and their C++ spelling.
#pragma once

#include <cstdint>
#include <span>
#include <string_view>

namespace aether::language {

// The types of the interface's values.
enum class InterfaceType : uint8_t { Float, Vec3, Rgb, Frame, Vertex, Hit, Scene, Path };

struct RuntimeField {
    InterfaceType owner;
    std::string_view name;
    InterfaceType type;
    std::string_view cpp;
    std::string_view description;
};

enum class MethodLowering : uint8_t {
    Constant, // opaque: a strategy calls it under `constant`, its record locally constant
    Language, // the compiler lowers it in the language's terms
};

struct RuntimeMethod {
    InterfaceType owner;
    std::string_view name;
    InterfaceType result;
    MethodLowering lowering;
    std::string_view cpp;
    std::string_view description;
    std::span<const InterfaceType> parameters;
};

// The field or method `name` of `owner`, or null.
const RuntimeField* FindRuntimeField(InterfaceType owner, std::string_view name);
const RuntimeMethod* FindRuntimeMethod(InterfaceType owner, std::string_view name);

} // namespace aether::language
