// Semantic analysis of a loaded program, in order: declarations, then the bodies (names,
// types, the rules of each kind of body). Every module of the program is checked, imported
// ones included.
#pragma once

#include "frontend/diagnostics.h"
#include "sema/module_loader.h"

namespace aether::sema {

void CheckProgram(const Program& program, frontend::DiagnosticEngine& diags);

} // namespace aether::sema
