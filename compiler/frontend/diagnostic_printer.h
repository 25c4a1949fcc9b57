// Renders diagnostics for people (clang style, with the source line, a caret and a ~~~ range)
// or for tools (one JSON document).
#pragma once

#include "frontend/diagnostics.h"
#include "frontend/source_manager.h"

#include <iosfwd>
#include <vector>

namespace aether::frontend {

struct TextStyle {
    bool color = false; // ANSI colours: only when writing to a terminal
};

// file:line:col: error: message [E0201]
//     let x = 1
//             ^
void PrintText(const std::vector<Diagnostic>& diagnostics, const SourceManager& sources,
               TextStyle style, std::ostream& out);

// {"diagnostics": [{"file": ..., "line": ..., "column": ..., "end_line": ..., ...}, ...]}
void PrintJson(const std::vector<Diagnostic>& diagnostics, const SourceManager& sources,
               std::ostream& out);

} // namespace aether::frontend
