// A stable text form of the syntax tree for golden tests (`aethc check --dump-ast`): one node
// per line, indented by depth, with its source position as line:col.
#pragma once

#include "frontend/ast.h"
#include "frontend/source_manager.h"

#include <iosfwd>

namespace aether::frontend {

void DumpAst(const Module& module, const SourceFile& file, std::ostream& out);

} // namespace aether::frontend
