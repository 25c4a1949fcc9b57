#include "sema/check.h"

#include "sema/body_checker.h"
#include "sema/declarations.h"

namespace aether::sema {

Semantics CheckProgram(const Program& program, frontend::DiagnosticEngine& diags,
                       SymbolIndex* index) {
    Semantics semantics;
    ProgramTypes types(semantics);
    types.index = index;
    for (const auto& module : program.modules) {
        for (const auto& item : module->ast.items) {
            types.owners.emplace(item.get(), module.get());
        }
    }
    for (const auto& module : program.modules) {
        if (diags.LimitReached()) {
            return semantics;
        }
        CheckDeclarations(module->ast, diags);
        CheckBodies(*module, types, diags);
    }
    return semantics;
}

} // namespace aether::sema
