// What semantic analysis decided, kept for the passes after it: the type of every checked
// expression, what every name used as a value or callee resolves to, and every item call's
// arguments in the callee's parameter order (named arguments placed, defaults filled in).
// Lowering reads these tables instead of resolving names again, so the checker's answer is the
// only one.
#pragma once

#include "frontend/ast.h"
#include "sema/module_loader.h"
#include "sema/type.h"

#include <memory>
#include <unordered_map>
#include <vector>

namespace aether::language {
struct Builtin;
}

namespace aether::sema {

// What a name resolves to. A local is identified by its declaration's range (a parameter, a
// binding, a loop variable or an integrator function's name), which is unique in a program.
struct Resolution {
    enum class Kind : uint8_t { Local, Item, Builtin, Module };
    Kind kind = Kind::Local;
    frontend::SourceRange declaration;          // Local
    const frontend::Item* item = nullptr;       // Item
    const LoadedModule* module = nullptr;       // Item: its defining module
    const language::Builtin* builtin = nullptr; // Builtin
};

struct Semantics {
    Semantics() : types(std::make_unique<TypeTable>()) {}

    // The type of an expression, null for one the checker did not reach.
    const Type* TypeOf(const frontend::Expr& e) const {
        const auto it = expressionTypes.find(&e);
        return it == expressionTypes.end() ? nullptr : it->second;
    }
    // What a name resolves to, null for one the checker did not resolve (an error).
    const Resolution* ResolutionOf(const frontend::NameExpr& e) const {
        const auto it = names.find(&e);
        return it == names.end() ? nullptr : &it->second;
    }
    // An item call's arguments in parameter order (a default's expression where none was
    // given), null for calls of anything but an item with a signature.
    const std::vector<const frontend::Expr*>* ArgumentsOf(const frontend::CallExpr& e) const {
        const auto it = itemCallArguments.find(&e);
        return it == itemCallArguments.end() ? nullptr : &it->second;
    }

    // The item a call calls (by name, or as alias.item), null for calls of anything else.
    const Resolution* CalleeOf(const frontend::CallExpr& e) const {
        const auto it = calledItems.find(&e);
        return it == calledItems.end() ? nullptr : &it->second;
    }
    // The item `alias.name` names, null for other member expressions.
    const Resolution* ItemOf(const frontend::MemberExpr& e) const {
        const auto it = memberItems.find(&e);
        return it == memberItems.end() ? nullptr : &it->second;
    }
    // The type a local was declared with, by its declaration's range.
    const Type* TypeOfLocal(frontend::SourceRange declaration) const {
        const auto it = localTypes.find(Key(declaration));
        return it == localTypes.end() ? nullptr : it->second;
    }
    static uint64_t Key(frontend::SourceRange r) {
        return (uint64_t{r.begin.file} << 32) | r.begin.offset;
    }

    std::unique_ptr<TypeTable> types; // owns every Type the tables point at
    std::unordered_map<const frontend::Expr*, const Type*> expressionTypes;
    std::unordered_map<const frontend::NameExpr*, Resolution> names;
    std::unordered_map<const frontend::CallExpr*, std::vector<const frontend::Expr*>>
        itemCallArguments;
    std::unordered_map<const frontend::CallExpr*, Resolution> calledItems;
    std::unordered_map<const frontend::MemberExpr*, Resolution> memberItems;
    std::unordered_map<uint64_t, const Type*> localTypes; // by Key(declaration)
    // The result type of each checked signature with a body (void where none is written).
    std::unordered_map<const frontend::Signature*, const Type*> resultTypes;
};

} // namespace aether::sema
