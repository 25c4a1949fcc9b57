// Name resolution of one loaded module, and the rules that depend on where a name is used:
// every name refers to a local, an item of the module or of an import, or a built-in; types
// name built-in types or structs; strategies stay pure (no var, assignment or loop), random
// numbers are drawn only in strategies and mutations, the film and the integrand are used only
// outside them. Also warns about unused bindings and imports.
#pragma once

#include "frontend/diagnostics.h"
#include "sema/module_loader.h"

namespace aether::sema {

void ResolveNames(const LoadedModule& module, frontend::DiagnosticEngine& diags);

} // namespace aether::sema
