// What semantic analysis learned about names, kept for tools that answer questions about a
// position in the source (the language server): every declaration and every use of a name,
// with the declaration it resolves to and its type. Filled while the bodies are checked, so it
// holds exactly the resolution the checker used.
#pragma once

#include "frontend/ast.h"
#include "frontend/source_manager.h"

#include <optional>
#include <string>
#include <vector>

namespace aether::sema {

enum class SymbolKind : uint8_t {
    Local,   // a parameter, binding, loop variable or integrator function
    Item,    // a module item: its kind is the item's
    Field,   // a field of a struct
    Builtin, // a built-in function, constant, type or global
    Module,  // an import's alias
};

struct SymbolReference {
    frontend::SourceRange use; // the name as written (a declaration's own name, too)
    // Where the name is declared, possibly in another file; none for built-ins.
    std::optional<frontend::SourceRange> declaration;
    SymbolKind kind = SymbolKind::Local;
    std::string name;
    std::string type;                     // as diagnostics print it; empty if none
    const frontend::Item* item = nullptr; // the item named, for SymbolKind::Item
    bool isDeclaration = false;
};

class SymbolIndex {
public:
    void Add(SymbolReference reference) { references_.push_back(std::move(reference)); }

    // The innermost reference whose name covers `offset` of `file` (its last byte included, so
    // that a cursor just after a name finds it), or null.
    const SymbolReference* At(frontend::FileId file, uint32_t offset) const;

    const std::vector<SymbolReference>& References() const { return references_; }

private:
    std::vector<SymbolReference> references_;
};

} // namespace aether::sema
