#include "sema/builtin_calls.h"

#include "language/builtins.h"
#include "language/runtime_interface.h"

#include <algorithm>
#include <array>
#include <optional>

namespace aether::sema {

namespace {

std::string Signature(std::string_view name, const std::vector<const Type*>& args) {
    std::string s = std::string(name) + "(";
    for (size_t i = 0; i < args.size(); ++i) {
        s += (i ? ", " : "") + ToString(args[i]);
    }
    return s + ")";
}

CallTyping NoOverload(std::string_view name, const std::vector<const Type*>& args,
                      std::string_view expected) {
    return {nullptr, "no overload of '" + std::string(name) + "' takes " + Signature("", args)
                         + "; expected " + std::string(expected)};
}

// The runtime types whose members runtime_interface.def lists.
std::optional<language::InterfaceType> InterfaceOf(const Type* t) {
    if (!t->Is(TypeKind::Runtime)) {
        return std::nullopt;
    }
    switch (t->runtime) {
    case RuntimeKind::Vertex:
        return language::InterfaceType::Vertex;
    case RuntimeKind::Hit:
        return language::InterfaceType::Hit;
    case RuntimeKind::Scene:
        return language::InterfaceType::Scene;
    case RuntimeKind::Path:
        return language::InterfaceType::Path;
    default:
        return std::nullopt;
    }
}

const Type* TypeOf(language::InterfaceType t, TypeTable& types) {
    using language::InterfaceType;
    switch (t) {
    case InterfaceType::Float:
        return types.Float();
    case InterfaceType::Vec3:
        return types.Vector(3);
    case InterfaceType::Rgb:
        return types.Rgb();
    case InterfaceType::Path:
        return types.Runtime(RuntimeKind::Path);
    case InterfaceType::Frame:
        return types.Runtime(RuntimeKind::Frame);
    case InterfaceType::Vertex:
        return types.Runtime(RuntimeKind::Vertex);
    case InterfaceType::Hit:
        return types.Runtime(RuntimeKind::Hit);
    case InterfaceType::Scene:
        return types.Runtime(RuntimeKind::Scene);
    }
    return types.Error();
}

bool AnyOpaque(const std::vector<const Type*>& args) {
    return std::any_of(args.begin(), args.end(), [](const Type* t) { return t->IsOpaque(); });
}

// float, int, vecN and rgb: the types that math applies to componentwise.
bool IsComponentwise(const Type* t) {
    return t->IsNumeric() || t->Is(TypeKind::Vector) || t->Is(TypeKind::Rgb);
}

const Type* Componentwise(const Type* t, TypeTable& types) {
    return t->Is(TypeKind::Int) ? types.Float() : t;
}

} // namespace

CallTyping TypeBuiltinCall(std::string_view name, const std::vector<std::string>& generic,
                           const std::vector<const Type*>& args, TypeTable& types) {
    const size_t n = args.size();
    const bool opaque = AnyOpaque(args);
    auto arity = [&](size_t expected) -> std::optional<CallTyping> {
        if (n != expected) {
            return CallTyping{nullptr,
                              "'" + std::string(name) + "' takes " + std::to_string(expected)
                                  + " argument" + (expected == 1 ? "" : "s") + ", but "
                                  + std::to_string(n) + (n == 1 ? " was" : " were") + " given"};
        }
        return std::nullopt;
    };
    // One argument of one kind, and a result that does not depend on it.
    auto oneOf = [&](TypeKind kind, std::string_view expected, const Type* result) -> CallTyping {
        if (auto e = arity(1)) {
            return *e;
        }
        if (!opaque && !args[0]->Is(kind)) {
            return NoOverload(name, args, expected);
        }
        return {result, ""};
    };

    const language::Builtin* builtin = language::FindBuiltin(name);
    if (!builtin) {
        return {nullptr, "'" + std::string(name) + "' cannot be called"};
    }
    using S = language::BuiltinSignature;
    const S signature = builtin->signature;
    const language::BuiltinId id = builtin->id;
    using Id = language::BuiltinId;

    if (signature == S::UnaryMath || signature == S::KeepsType) {
        if (auto e = arity(1)) {
            return *e;
        }
        if (opaque) {
            return {args[0]->IsOpaque() ? types.Unknown() : args[0], ""};
        }
        if (!IsComponentwise(args[0])) {
            return NoOverload(name, args, "a float, int, vector or rgb");
        }
        const bool keepsInt = signature == S::KeepsType;
        return {keepsInt ? args[0] : Componentwise(args[0], types), ""};
    }
    if (signature == S::BinaryMath || signature == S::MinMax) {
        if (auto e = arity(2)) {
            return *e;
        }
        if (opaque) {
            return {types.Unknown(), ""};
        }
        if (args[0]->IsNumeric() && args[1]->IsNumeric()) {
            const bool ints =
                args[0]->Is(TypeKind::Int) && args[1]->Is(TypeKind::Int) && signature == S::MinMax;
            return {ints ? types.Int() : types.Float(), ""};
        }
        if (id != Id::Atan2 && IsComponentwise(args[0])
            && (args[1] == args[0] || args[1]->IsNumeric())) {
            return {args[0], ""};
        }
        return NoOverload(name, args, "two numbers, or a vector or rgb and a number");
    }
    if (signature == S::Clamp) {
        if (auto e = arity(3)) {
            return *e;
        }
        if (opaque) {
            return {types.Unknown(), ""};
        }
        if (IsComponentwise(args[0]) && args[1]->IsNumeric() && args[2]->IsNumeric()) {
            const bool ints = std::all_of(args.begin(), args.end(),
                                          [](const Type* t) { return t->Is(TypeKind::Int); });
            return {ints ? types.Int() : Componentwise(args[0], types), ""};
        }
        return NoOverload(name, args, "(value, low, high) with numeric bounds");
    }
    if (signature == S::Select) {
        if (auto e = arity(3)) {
            return *e;
        }
        if (!args[0]->IsOpaque() && !args[0]->Is(TypeKind::Bool)) {
            return NoOverload(name, args, "(bool, T, T)");
        }
        if (IsAssignable(args[2], args[1])) {
            return {args[1]->IsOpaque() ? args[2] : args[1], ""};
        }
        return NoOverload(name, args, "(bool, T, T) with both values of one type");
    }
    if (signature == S::DotOrCross) {
        if (auto e = arity(2)) {
            return *e;
        }
        const int width = id == Id::Cross ? 3 : 0;
        const bool ok = opaque
                        || (args[0]->Is(TypeKind::Vector) && args[0] == args[1]
                            && (width == 0 || args[0]->width == width));
        if (!ok) {
            return NoOverload(name, args, width ? "(vec3, vec3)" : "two vectors of one size");
        }
        return {id == Id::Dot ? types.Float() : types.Vector(3), ""};
    }
    if (signature == S::LengthOrNormalize) {
        if (auto e = arity(1)) {
            return *e;
        }
        if (!opaque && !args[0]->Is(TypeKind::Vector)) {
            return NoOverload(name, args, "a vector");
        }
        return {id == Id::Length ? types.Float() : (opaque ? types.Unknown() : args[0]), ""};
    }
    if (signature == S::Transpose) {
        return oneOf(TypeKind::Mat3, "a mat3", types.Mat3());
    }
    if (signature == S::Luminance) {
        return oneOf(TypeKind::Rgb, "an rgb", types.Float());
    }
    if (signature == S::Uniform) {
        if (auto e = arity(0)) {
            return *e;
        }
        return {id == Id::Uniform ? types.Float() : types.Vector(id == Id::Uniform2 ? 2 : 3), ""};
    }
    // A strategy's require(condition): no sample where the condition fails.
    if (signature == S::Require) {
        return oneOf(TypeKind::Bool, "a bool", types.Void());
    }
    if (signature == S::Choose) {
        if (n != 1 && n != 2) {
            return {nullptr, "'choose' takes the items and, optionally, their weights"};
        }
        if (opaque) {
            return {args[0]->Is(TypeKind::Array) ? args[0]->element : types.Unknown(), ""};
        }
        if (!args[0]->Is(TypeKind::Array)) {
            return NoOverload(name, args, "an array of items");
        }
        if (n == 2) {
            const Type* w = args[1];
            const bool numeric =
                w->Is(TypeKind::Array) && (w->element->IsNumeric() || w->element->IsOpaque());
            if (!numeric) {
                return NoOverload(name, args, "(items, weights) with an array of numbers");
            }
            if (args[0]->size && w->size && *args[0]->size != *w->size) {
                return {nullptr,
                        "'choose' needs one weight per item: " + std::to_string(*args[0]->size)
                            + " items, " + std::to_string(*w->size) + " weights"};
            }
        }
        return {args[0]->element, ""};
    }
    if (signature == S::PathMeasure) {
        if (auto e = arity(1)) {
            return *e;
        }
        if (!opaque && args[0] != types.Runtime(RuntimeKind::Path)) {
            return NoOverload(name, args, "a Path");
        }
        return {id == Id::Integrand ? types.Rgb() : types.Vector(2), ""};
    }
    if (signature == S::ConditionalPdf) {
        if (auto e = arity(3)) {
            return *e;
        }
        const Type* path = types.Runtime(RuntimeKind::Path);
        const bool ok =
            (args[0]->IsOpaque()
             || (args[0]->Is(TypeKind::Callable) && args[0]->callable == CallableKind::Mutation))
            && IsAssignable(args[1], path) && IsAssignable(args[2], path);
        if (!ok) {
            return NoOverload(name, args, "(mutation, Path, Path)");
        }
        return {types.Float(), ""};
    }
    if (signature == S::Combine) {
        if (generic.size() != 1 || !language::IsHeuristic(generic[0])) {
            return {nullptr, "'combine' needs one MIS heuristic, e.g. combine<power>(a, b)"};
        }
        const Type* path = types.Runtime(RuntimeKind::Path);
        const bool list =
            n == 1 && args[0]->Is(TypeKind::Array) && IsAssignable(args[0]->element, path);
        const bool paths = n >= 1 && std::all_of(args.begin(), args.end(), [&](const Type* t) {
                               return IsAssignable(t, path);
                           });
        if (!list && !paths) {
            return NoOverload(name, args, "candidate paths, or one array of them");
        }
        return {types.Array(types.Runtime(RuntimeKind::Candidate), std::nullopt), ""};
    }
    // Constructors of the built-in types.
    if (signature == S::VectorConstructor) {
        const int width = id == Id::Vec2 ? 2 : id == Id::Vec3 ? 3 : 4;
        int components = 0;
        for (const Type* a : args) {
            components += a->Is(TypeKind::Vector) ? a->width : 1;
            if (!a->IsOpaque() && !a->IsNumeric() && !a->Is(TypeKind::Vector)) {
                return NoOverload(name, args, "numbers and vectors");
            }
        }
        if (!opaque && !(components == width || (n == 1 && args[0]->IsNumeric()))) {
            return {nullptr, "'" + std::string(name) + "' needs " + std::to_string(width)
                                 + " components (or one number for all), but "
                                 + std::to_string(components) + " were given"};
        }
        return {types.Vector(width), ""};
    }
    if (signature == S::RgbConstructor) {
        const bool ok =
            opaque
            || ((n == 1 || n == 3) && std::all_of(args.begin(), args.end(), [](const Type* t) {
                    return t->IsNumeric();
                }));
        if (!ok) {
            return NoOverload(name, args, "one number (grey) or three (red, green, blue)");
        }
        return {types.Rgb(), ""};
    }
    if (signature == S::MatrixConstructor) {
        const Type* v3 = types.Vector(3);
        const bool ok =
            opaque || (n == 3 && std::all_of(args.begin(), args.end(), [&](const Type* t) {
                           return t == v3;
                       }));
        if (!ok) {
            return NoOverload(name, args, "three vec3 columns");
        }
        return {types.Mat3(), ""};
    }
    if (signature == S::PathConstructor) {
        if (auto e = arity(0)) {
            return *e;
        }
        return {types.Runtime(RuntimeKind::Path), ""};
    }
    if (signature == S::FrameConstructor) {
        if (auto e = arity(1)) {
            return *e;
        }
        if (!opaque && args[0] != types.Vector(3)) {
            return NoOverload(name, args, "the frame's normal, a vec3");
        }
        return {types.Runtime(RuntimeKind::Frame), ""};
    }
    if (signature == S::Conversion) {
        if (auto e = arity(1)) {
            return *e;
        }
        if (!opaque && !args[0]->IsNumeric()) {
            return NoOverload(name, args, "a number");
        }
        return {id == Id::Float ? types.Float() : types.Int(), ""};
    }
    return {nullptr, "'" + std::string(name) + "' cannot be called"};
}

CallTyping TypeMethodCall(const Type* base, std::string_view member,
                          const std::vector<const Type*>& args, TypeTable& types) {
    const Type* path = types.Runtime(RuntimeKind::Path);
    auto expect = [&](std::vector<const Type*> params, const Type* result) -> CallTyping {
        bool ok = params.size() == args.size();
        for (size_t i = 0; ok && i < params.size(); ++i) {
            ok = IsAssignable(args[i], params[i]);
        }
        if (!ok) {
            return {nullptr, "'" + ToString(base) + "." + std::string(member) + "' takes "
                                 + Signature("", params) + ", but was given "
                                 + Signature("", args)};
        }
        return {result, ""};
    };
    if (base->Is(TypeKind::Runtime) && base->runtime == RuntimeKind::Path) {
        if (member == "append") {
            const bool ok = !args.empty()
                            && (args[0]->IsOpaque()
                                || (args[0]->Is(TypeKind::Callable)
                                    && args[0]->callable == CallableKind::Strategy));
            if (!ok) {
                return {nullptr, "'Path.append' takes a strategy and its arguments"};
            }
            return {types.Void(), ""};
        }
        if (member == "sample") {
            return expect({}, types.Void());
        }
        if (member == "pdf") {
            return expect({}, types.Float());
        }
        if (member == "size") {
            return expect({}, types.Int());
        }
        if (member == "back") {
            return expect({}, types.Runtime(RuntimeKind::Vertex));
        }
        if (member == "slice") {
            return expect({types.Int(), types.Int()}, path);
        }
        if (member == "concat") {
            return expect({path}, path);
        }
        if (member == "reverse") {
            return expect({}, path);
        }
    }
    if (base->Is(TypeKind::Array)) {
        if (member == "append") {
            return expect({base->element}, types.Void());
        }
        if (member == "size") {
            return expect({}, types.Int());
        }
    }
    if (base->Is(TypeKind::Runtime) && base->runtime == RuntimeKind::Film && member == "record") {
        return expect({types.Vector(2), types.Rgb()}, types.Void());
    }
    // A table's sample draws its own uniforms (one per dimension) and warps them to follow it.
    if (base->Is(TypeKind::Runtime) && member == "sample"
        && (base->runtime == RuntimeKind::Table1D || base->runtime == RuntimeKind::Table2D)) {
        return expect({}, base->runtime == RuntimeKind::Table1D ? types.Float() : types.Vector(2));
    }
    if (base->Is(TypeKind::Runtime) && base->runtime == RuntimeKind::Frame
        && (member == "to_world" || member == "to_local")) {
        return expect({types.Vector(3)}, types.Vector(3));
    }
    // Vertices, the scene and hit records: the runtime's interface (runtime_interface.def).
    if (const auto owner = InterfaceOf(base)) {
        if (const language::RuntimeMethod* m = language::FindRuntimeMethod(*owner, member)) {
            std::vector<const Type*> params;
            for (const language::InterfaceType p : m->parameters) {
                params.push_back(TypeOf(p, types));
            }
            return expect(params, TypeOf(m->result, types));
        }
    }
    return {nullptr, ""};
}

const Type* TypeField(const Type* base, std::string_view member, TypeTable& types) {
    if (base->Is(TypeKind::Vector)) {
        static constexpr std::string_view kNames = "xyzw";
        const size_t i = kNames.find(member);
        if (member.size() == 1 && i != std::string_view::npos && int(i) < base->width) {
            return types.Float();
        }
        return nullptr;
    }
    if (base->Is(TypeKind::Rgb)) {
        return member == "r" || member == "g" || member == "b" ? types.Float() : nullptr;
    }
    if (base->Is(TypeKind::Runtime)) {
        switch (base->runtime) {
        case RuntimeKind::Candidate:
            return member == "weight" ? types.Float()
                   : member == "path" ? types.Runtime(RuntimeKind::Path)
                                      : nullptr;
        default:
            break;
        }
        if (const auto owner = InterfaceOf(base)) {
            const language::RuntimeField* f = language::FindRuntimeField(*owner, member);
            return f ? TypeOf(f->type, types) : nullptr;
        }
    }
    return nullptr;
}

} // namespace aether::sema
