// LSP positions (0-based line and character) and byte offsets into a document. Characters
// count UTF-16 code units unless the client agreed to UTF-8 (`positionEncoding`).
#pragma once

#include "frontend/source_manager.h"

#include <cstdint>

namespace aether::driver::lsp {

enum class PositionEncoding { Utf16, Utf8 };

struct Position {
    int64_t line = 0;
    int64_t character = 0;
};

// The byte offset of an LSP position, clamped to the line's end and the file's.
uint32_t OffsetOf(const frontend::SourceFile& file, Position position, PositionEncoding encoding);

Position PositionOf(const frontend::SourceFile& file, uint32_t offset, PositionEncoding encoding);

} // namespace aether::driver::lsp
