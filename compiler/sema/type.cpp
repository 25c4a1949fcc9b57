#include "sema/type.h"

#include "frontend/ast.h"

namespace aether::sema {

namespace {

const char* RuntimeName(RuntimeKind k) {
    switch (k) {
    case RuntimeKind::Frame:
        return "Frame";
    case RuntimeKind::Vertex:
        return "Vertex";
    case RuntimeKind::Path:
        return "Path";
    case RuntimeKind::Scene:
        return "Scene";
    case RuntimeKind::Hit:
        return "Hit";
    case RuntimeKind::Film:
        return "Film";
    case RuntimeKind::Candidate:
        return "Candidate";
    case RuntimeKind::Table1D:
        return "Table1D";
    case RuntimeKind::Table2D:
        return "Table2D";
    }
    return "?";
}

std::string List(const std::vector<const Type*>& types) {
    std::string s;
    for (size_t i = 0; i < types.size(); ++i) {
        s += (i ? ", " : "") + ToString(types[i]);
    }
    return s;
}

} // namespace

std::string ToString(const Type* t) {
    switch (t->kind) {
    case TypeKind::Error:
        return "<error>";
    case TypeKind::Unknown:
        return "<unknown>";
    case TypeKind::Void:
        return "void";
    case TypeKind::Bool:
        return "bool";
    case TypeKind::Int:
        return "int";
    case TypeKind::Float:
        return "float";
    case TypeKind::String:
        return "string";
    case TypeKind::Vector:
        return "vec" + std::to_string(t->width);
    case TypeKind::Mat3:
        return "mat3";
    case TypeKind::Rgb:
        return "rgb";
    case TypeKind::Runtime:
        return RuntimeName(t->runtime);
    case TypeKind::Struct:
        return t->structItem->name.name;
    case TypeKind::Array:
        return "[" + ToString(t->element) + (t->size ? "; " + std::to_string(*t->size) : "") + "]";
    case TypeKind::Tuple:
        return "(" + List(t->elements) + ")";
    case TypeKind::Callable: {
        const char* kind = t->callable == CallableKind::Strategy   ? "strategy"
                           : t->callable == CallableKind::Mutation ? "mutation"
                                                                   : "fn";
        return std::string(kind) + "(" + List(t->elements) + ") -> " + ToString(t->result);
    }
    case TypeKind::Module:
        return "module";
    }
    return "?";
}

const Type* TypeTable::Intern(Type t) {
    // The printed form identifies a type, except that two structs may share a name (in
    // different modules): their address disambiguates.
    std::string key = ToString(&t);
    if (t.kind == TypeKind::Struct) {
        key += "@" + std::to_string(reinterpret_cast<uintptr_t>(t.structItem));
    }
    auto [it, inserted] = types_.try_emplace(key);
    if (inserted) {
        it->second = std::make_unique<Type>(std::move(t));
    }
    return it->second.get();
}

const Type* TypeTable::Simple(TypeKind kind) {
    return Intern(Type(kind));
}

const Type* TypeTable::Vector(int width) {
    Type t(TypeKind::Vector);
    t.width = width;
    return Intern(std::move(t));
}

const Type* TypeTable::Runtime(RuntimeKind kind) {
    Type t(TypeKind::Runtime);
    t.runtime = kind;
    return Intern(std::move(t));
}

const Type* TypeTable::Struct(const frontend::StructItem* item) {
    Type t(TypeKind::Struct);
    t.structItem = item;
    return Intern(std::move(t));
}

const Type* TypeTable::Array(const Type* element, std::optional<uint64_t> size) {
    Type t(TypeKind::Array);
    t.element = element;
    t.size = size;
    return Intern(std::move(t));
}

const Type* TypeTable::Tuple(std::vector<const Type*> elements) {
    Type t(TypeKind::Tuple);
    t.elements = std::move(elements);
    return Intern(std::move(t));
}

const Type* TypeTable::Callable(CallableKind kind, std::vector<const Type*> parameters,
                                const Type* result) {
    Type t(TypeKind::Callable);
    t.callable = kind;
    t.elements = std::move(parameters);
    t.result = result;
    return Intern(std::move(t));
}

bool IsAssignable(const Type* from, const Type* to) {
    if (from == to || from->IsOpaque() || to->IsOpaque()) {
        return true;
    }
    if (from->Is(TypeKind::Int) && to->Is(TypeKind::Float)) {
        return true;
    }
    if (from->Is(TypeKind::Array) && to->Is(TypeKind::Array) && !to->size) {
        return IsAssignable(from->element, to->element);
    }
    if (from->Is(TypeKind::Tuple) && to->Is(TypeKind::Tuple)
        && from->elements.size() == to->elements.size()) {
        for (size_t i = 0; i < from->elements.size(); ++i) {
            if (!IsAssignable(from->elements[i], to->elements[i])) {
                return false;
            }
        }
        return true;
    }
    return false;
}

} // namespace aether::sema
