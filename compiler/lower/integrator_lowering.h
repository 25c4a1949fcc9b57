// The first pass of an integrator: its syntax tree, checked, as integrator IR
// (lower/integrator_ir.h). Names, types and argument orders come from sema's tables
// (sema/semantics.h), never from a second lookup. A construct the IR does not express yet
// is reported at its source (E0606), as is an appended `extern strategy` the runtime does not
// implement (E0607).
#pragma once

#include "frontend/diagnostics.h"
#include "lower/integrator_ir.h"
#include "sema/module_loader.h"
#include "sema/semantics.h"

#include <optional>
#include <string_view>

namespace aether::lower {

// Whether the module defines an integrator.
bool DefinesIntegrator(const sema::LoadedModule& module);

// The module's integrator called `name` (its only one where name is empty) as IR; nothing,
// after a diagnostic, where there is no such integrator or it uses what the IR lacks.
std::optional<ir::Integrator> LowerIntegrator(const sema::Program& program,
                                              const sema::LoadedModule& module,
                                              const sema::Semantics& semantics,
                                              std::string_view name,
                                              frontend::DiagnosticEngine& diags);

} // namespace aether::lower
