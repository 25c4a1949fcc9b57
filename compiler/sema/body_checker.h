// Checks the bodies of one loaded module: every name refers to a local, an item of the module
// or of an import, or a built-in; every expression has a type that fits where it is used
// (operators, calls and their arguments, members, conditions, returns); strategies stay pure
// (no var, assignment or loop); random numbers are drawn only in strategies and mutations, and
// the film and the integrand are used only outside them. Warns about unused bindings and
// imports. Parts of the runtime's interface not described here (vertex fields, hit records)
// have the opaque type Unknown, which is accepted wherever a type is expected.
#pragma once

#include "frontend/diagnostics.h"
#include "sema/module_loader.h"
#include "sema/semantics.h"
#include "sema/symbol_index.h"
#include "sema/type.h"

#include <unordered_map>

namespace aether::sema {

// What the checks of a program's modules share.
struct ProgramTypes {
    explicit ProgramTypes(Semantics& s) : types(*s.types), semantics(s) {}

    TypeTable& types;
    Semantics& semantics; // what the checks decide, for the passes after them
    std::unordered_map<const frontend::Item*, const LoadedModule*> owners; // defining module
    std::unordered_map<const frontend::Item*, const Type*> itemTypes;      // memoized
    std::unordered_map<const frontend::Item*, const Type*> constTypes;     // checked constants
    SymbolIndex* index = nullptr; // filled when a tool asked for it
};

void CheckBodies(const LoadedModule& module, ProgramTypes& program,
                 frontend::DiagnosticEngine& diags);

} // namespace aether::sema
