#include "language/runtime_interface.h"

#include <array>

namespace aether::language {

namespace {

using T = InterfaceType;

constexpr std::array kFields = {
#define AETHER_RUNTIME_FIELD(owner, name, type, cpp, description)                                  \
    RuntimeField{T::owner, #name, T::type, cpp, description},
#include "language/runtime_interface.def"
};

// Each method's parameter types, as an array of its own that the table's span points at; the
// first element is a placeholder, since an array cannot be empty (a method without parameters).
#define AETHER_RUNTIME_METHOD(owner, name, result, how, cpp, description, ...)                     \
    constexpr T k##owner##_##name##Parameters[] = {T::Float __VA_OPT__(, ) __VA_ARGS__};
using enum InterfaceType;
#include "language/runtime_interface.def"

constexpr std::array kMethods = {
#define AETHER_RUNTIME_METHOD(owner, name, result, how, cpp, description, ...)                     \
    RuntimeMethod{T::owner,                                                                        \
                  #name,                                                                           \
                  T::result,                                                                       \
                  MethodLowering::how,                                                             \
                  cpp,                                                                             \
                  description,                                                                     \
                  std::span(k##owner##_##name##Parameters).subspan(1)},
#include "language/runtime_interface.def"
};

} // namespace

const RuntimeField* FindRuntimeField(InterfaceType owner, std::string_view name) {
    for (const RuntimeField& f : kFields) {
        if (f.owner == owner && f.name == name) {
            return &f;
        }
    }
    return nullptr;
}

const RuntimeMethod* FindRuntimeMethod(InterfaceType owner, std::string_view name) {
    for (const RuntimeMethod& m : kMethods) {
        if (m.owner == owner && m.name == name) {
            return &m;
        }
    }
    return nullptr;
}

} // namespace aether::language
