#include "language/builtins.h"

#include <array>

namespace aether::language {

namespace {

using K = BuiltinKind;
using C = BuiltinContext;
using S = BuiltinSignature;

constexpr std::array kBuiltins = {
#define AETHER_BUILTIN(id, name, kind, context, signature, symbolic, cpp)                          \
    Builtin{BuiltinId::id, name, K::kind, C::context, S::signature, cpp},
#include "language/builtins.def"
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

const Builtin& BuiltinInfo(BuiltinId id) {
    return kBuiltins[static_cast<size_t>(id)];
}

std::span<const Builtin> AllBuiltins() {
    return kBuiltins;
}

bool IsHeuristic(std::string_view name) {
    return name == "balance" || name == "power" || name == "cutoff" || name == "maximum";
}

} // namespace aether::language
