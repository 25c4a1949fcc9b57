// Semantic analysis of a loaded program, in order: declarations, then the bodies (names,
// types, the rules of each kind of body). Every module of the program is checked, imported
// ones included.
#pragma once

#include "frontend/diagnostics.h"
#include "sema/module_loader.h"
#include "sema/semantics.h"
#include "sema/symbol_index.h"

namespace aether::sema {

// Returns the checker's tables (sema/semantics.h); they hold for the program only where no error
// was reported. `index`, if given, receives every declaration and use of a name
// (sema/symbol_index.h).
Semantics CheckProgram(const Program& program, frontend::DiagnosticEngine& diags,
                       SymbolIndex* index = nullptr);

} // namespace aether::sema
