// Types: those written in the source, those of items, and the built-in type names.
#include "sema/body_checker_impl.h"

#include <algorithm>

namespace aether::sema::body_checking {

const Type* BodyChecker::VisitNamed(const NamedType& t) {
    if (const Type* builtin = BuiltinType(t.name.name)) {
        Index(t.name.range, std::nullopt, SymbolKind::Builtin, t.name.name, builtin);
        return builtin;
    }
    if (const Visible* v = FindItem(t.name.name, t.name.range)) {
        if (const auto* s = v->item->As<StructItem>()) {
            IndexItem(t.name.range, *v);
            return types_.Struct(s);
        }
    }
    diags_.Report(DiagnosticKind::UnknownType, t.name.range,
                  "unknown type '" + t.name.name + "'" + Suggestion(t.name.name, true));
    return types_.Error();
}

const Type* BodyChecker::VisitTuple(const TupleType& t) {
    std::vector<const Type*> elements;
    for (const TypePtr& e : t.elements) {
        elements.push_back(Visit(*e));
    }
    return types_.Tuple(std::move(elements));
}

const Type* BodyChecker::VisitCallable(const CallableType& t) {
    std::vector<const Type*> parameters;
    for (const TypePtr& p : t.parameters) {
        parameters.push_back(Visit(*p));
    }
    return types_.Callable(t.isStrategy ? CallableKind::Strategy : CallableKind::Function,
                           std::move(parameters), Visit(*t.result));
}

const Signature* BodyChecker::SignatureOf(const Item& item) {
    if (const auto* f = item.As<FunctionItem>()) {
        return &f->signature;
    }
    if (const auto* s = item.As<StrategyItem>()) {
        return &s->signature;
    }
    if (const auto* m = item.As<MutationItem>()) {
        return &m->signature;
    }
    if (const auto* x = item.As<ExternItem>()) {
        return &x->signature;
    }
    return nullptr;
}

const Type* BodyChecker::BuiltinType(const std::string& name) {
    static const std::map<std::string, int> kVectors = {{"vec2", 2}, {"vec3", 3}, {"vec4", 4}};
    static const std::map<std::string, RuntimeKind> kRuntime = {
        {"Frame", RuntimeKind::Frame},    {"Vertex", RuntimeKind::Vertex},
        {"Path", RuntimeKind::Path},      {"Scene", RuntimeKind::Scene},
        {"Hit", RuntimeKind::Hit},        {"Table1D", RuntimeKind::Table1D},
        {"Table2D", RuntimeKind::Table2D}};
    if (name == "bool") {
        return types_.Bool();
    }
    if (name == "int") {
        return types_.Int();
    }
    if (name == "float") {
        return types_.Float();
    }
    if (name == "mat3") {
        return types_.Mat3();
    }
    if (name == "rgb") {
        return types_.Rgb();
    }
    if (auto it = kVectors.find(name); it != kVectors.end()) {
        return types_.Vector(it->second);
    }
    if (auto it = kRuntime.find(name); it != kRuntime.end()) {
        return types_.Runtime(it->second);
    }
    return nullptr;
}

// A type written in module `m` (this one or an imported one), resolved without
// diagnostics: those are reported where `m` itself is checked.
const Type* BodyChecker::ResolveTypeIn(const TypeRef& t, const LoadedModule& m) {
    if (const auto* n = t.As<NamedType>()) {
        if (const Type* builtin = BuiltinType(n->name.name)) {
            return builtin;
        }
        if (const StructItem* s = FindStructIn(m, n->name.name)) {
            return types_.Struct(s);
        }
        return types_.Error();
    }
    if (const auto* a = t.As<ArrayType>()) {
        return types_.Array(ResolveTypeIn(*a->element, m), a->size);
    }
    if (const auto* tuple = t.As<TupleType>()) {
        std::vector<const Type*> elements;
        for (const TypePtr& e : tuple->elements) {
            elements.push_back(ResolveTypeIn(*e, m));
        }
        return types_.Tuple(std::move(elements));
    }
    const auto& c = static_cast<const CallableType&>(t);
    std::vector<const Type*> parameters;
    for (const TypePtr& p : c.parameters) {
        parameters.push_back(ResolveTypeIn(*p, m));
    }
    return types_.Callable(c.isStrategy ? CallableKind::Strategy : CallableKind::Function,
                           std::move(parameters), ResolveTypeIn(*c.result, m));
}

const StructItem* BodyChecker::FindStructIn(const LoadedModule& m, const std::string& name) {
    for (const ItemPtr& item : m.ast.items) {
        if (item->name.name == name) {
            return item->As<StructItem>();
        }
    }
    for (size_t i = 0; i < m.imports.size(); ++i) {
        if (m.imports[i] && !m.ast.imports[i].alias) {
            for (const ItemPtr& item : m.imports[i]->ast.items) {
                if (item->name.name == name) {
                    return item->As<StructItem>();
                }
            }
        }
    }
    return nullptr;
}

// The type of an item used as a value: a callable for functions, strategies and
// mutations; the value's type for constants.
const Type* BodyChecker::TypeOfItem(const Visible& v) {
    if (auto it = program_.itemTypes.find(v.item); it != program_.itemTypes.end()) {
        return it->second;
    }
    const Type* type = types_.Unknown();
    if (const Signature* s = SignatureOf(*v.item)) {
        std::vector<const Type*> parameters;
        for (const Parameter& p : s->parameters) {
            parameters.push_back(ResolveTypeIn(*p.type, *v.from));
        }
        CallableKind kind = CallableKind::Function;
        if (v.item->As<StrategyItem>()
            || (v.item->As<ExternItem>() && v.item->As<ExternItem>()->isStrategy)) {
            kind = CallableKind::Strategy;
        } else if (v.item->As<MutationItem>()) {
            kind = CallableKind::Mutation;
        }
        type = types_.Callable(kind, std::move(parameters),
                               s->result ? ResolveTypeIn(*s->result, *v.from) : types_.Void());
    } else if (const auto* c = v.item->As<ConstItem>(); c && c->type) {
        type = ResolveTypeIn(*c->type, *v.from);
    } else if (auto it = program_.constTypes.find(v.item); it != program_.constTypes.end()) {
        type = it->second;
    } else {
        return types_.Unknown(); // a constant not checked yet: its type is not known yet
    }
    program_.itemTypes.emplace(v.item, type);
    return type;
}

} // namespace aether::sema::body_checking
