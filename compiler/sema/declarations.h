// The first check of semantic analysis: every name is declared once in its scope. Reports
// redefined items, parameters, struct fields and named arguments, each with a note at the
// earlier declaration.
#pragma once

#include "frontend/ast.h"
#include "frontend/diagnostics.h"

namespace aether::sema {

void CheckDeclarations(const frontend::Module& module, frontend::DiagnosticEngine& diags);

} // namespace aether::sema
