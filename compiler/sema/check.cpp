#include "sema/check.h"

#include "sema/declarations.h"
#include "sema/resolver.h"

namespace aether::sema {

void CheckProgram(const Program& program, frontend::DiagnosticEngine& diags) {
    for (const auto& module : program.modules) {
        if (diags.LimitReached()) {
            return;
        }
        CheckDeclarations(module->ast, diags);
        ResolveNames(*module, diags);
    }
}

} // namespace aether::sema
