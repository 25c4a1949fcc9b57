// The types of semantic analysis (docs/language.md §3), interned: two equal types are the
// same object, so types compare by pointer. `Error` marks an expression already diagnosed and
// silences further diagnostics about it; `Unknown` is the type of the parts of the runtime's
// interface not yet described to the type checker (vertex fields, hit records), accepted
// wherever a type is expected.
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace aether::frontend {
struct StructItem;
}

namespace aether::sema {

enum class TypeKind : uint8_t {
    Error,
    Unknown,
    Void,
    Bool,
    Int,
    Float,
    String,
    Vector, // vec2, vec3, vec4
    Mat3,
    Rgb,
    Runtime, // Frame, Vertex, Path, Scene, Hit, Film, Candidate, Table1D, Table2D
    Struct,
    Array,
    Tuple,
    Callable, // functions, strategies, mutations
    Module,   // an import alias
};

enum class RuntimeKind : uint8_t {
    Frame,
    Vertex,
    Path,
    Scene,
    Hit, // the record of what a ray reached (Scene.intersect)
    Film,
    Candidate,
    Table1D, // a piecewise-constant density on [0, 1) from the runtime (lights by power)
    Table2D, // one on [0, 1)^2 (an environment map's luminance)
};
enum class CallableKind : uint8_t { Function, Strategy, Mutation };

struct Type {
    explicit Type(TypeKind k) : kind(k) {}

    TypeKind kind;
    int width = 0;                                    // Vector
    RuntimeKind runtime = RuntimeKind::Frame;         // Runtime
    const frontend::StructItem* structItem = nullptr; // Struct
    const Type* element = nullptr;                    // Array
    std::optional<uint64_t> size;                     // Array: [T; N]
    std::vector<const Type*> elements;                // Tuple; Callable: parameter types
    const Type* result = nullptr;                     // Callable
    CallableKind callable = CallableKind::Function;   // Callable

    bool Is(TypeKind k) const { return kind == k; }
    // Error and Unknown: nothing more can be said, so nothing is reported.
    bool IsOpaque() const { return kind == TypeKind::Error || kind == TypeKind::Unknown; }
    bool IsNumeric() const { return kind == TypeKind::Int || kind == TypeKind::Float; }
};

std::string ToString(const Type* t);

class TypeTable {
public:
    const Type* Error() { return Simple(TypeKind::Error); }
    const Type* Unknown() { return Simple(TypeKind::Unknown); }
    const Type* Void() { return Simple(TypeKind::Void); }
    const Type* Bool() { return Simple(TypeKind::Bool); }
    const Type* Int() { return Simple(TypeKind::Int); }
    const Type* Float() { return Simple(TypeKind::Float); }
    const Type* String() { return Simple(TypeKind::String); }
    const Type* Mat3() { return Simple(TypeKind::Mat3); }
    const Type* Rgb() { return Simple(TypeKind::Rgb); }
    const Type* Module() { return Simple(TypeKind::Module); }
    const Type* Vector(int width);
    const Type* Runtime(RuntimeKind kind);
    const Type* Struct(const frontend::StructItem* item);
    const Type* Array(const Type* element, std::optional<uint64_t> size);
    const Type* Tuple(std::vector<const Type*> elements);
    const Type* Callable(CallableKind kind, std::vector<const Type*> parameters,
                         const Type* result);

private:
    const Type* Simple(TypeKind kind);
    const Type* Intern(Type t);

    std::map<std::string, std::unique_ptr<Type>> types_;
};

// Whether a value of type `from` may be used where `to` is expected: the same type, an int
// where a float is expected, a fixed-size array where an unsized one is, or an opaque type.
bool IsAssignable(const Type* from, const Type* to);

} // namespace aether::sema
