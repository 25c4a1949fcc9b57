// Reading source files from disk into the SourceManager, with diagnostics (not exceptions)
// for what a user can get wrong: a missing or unreadable file, a directory, a huge file.
#pragma once

#include "frontend/diagnostics.h"
#include "frontend/source_manager.h"

#include <string>

namespace aether::frontend {

// Files larger than this are refused: offsets are 32-bit, and no sampling program is this big.
inline constexpr size_t kMaxSourceFileBytes = size_t(256) << 20;

// The file at `path`, or null after reporting why it cannot be read.
const SourceFile* ReadSourceFile(const std::string& path, SourceManager& sources,
                                 DiagnosticEngine& diags);

} // namespace aether::frontend
