#include "driver/lsp/positions.h"

#include <algorithm>
#include <string_view>

namespace aether::driver::lsp {

namespace {

// Bytes of the UTF-8 sequence that starts with `lead` (1 for a stray continuation byte).
int SequenceLength(unsigned char lead) {
    return lead >= 0xF0 ? 4 : lead >= 0xE0 ? 3 : lead >= 0xC0 ? 2 : 1;
}

uint32_t LineCount(const frontend::SourceFile& file) {
    return file.Position(static_cast<uint32_t>(file.Text().size())).line;
}

} // namespace

uint32_t OffsetOf(const frontend::SourceFile& file, Position position, PositionEncoding encoding) {
    const std::string_view text = file.Text();
    const int64_t line = position.line;
    const int64_t character = position.character;
    if (line < 0 || character < 0) {
        return 0;
    }
    if (line >= LineCount(file)) {
        return static_cast<uint32_t>(text.size());
    }
    const std::string_view lineText = file.Line(static_cast<uint32_t>(line) + 1);
    const auto begin = static_cast<uint32_t>(lineText.data() - text.data());
    if (encoding == PositionEncoding::Utf8) {
        return begin + static_cast<uint32_t>(std::min<int64_t>(character, lineText.size()));
    }
    int64_t units = 0;
    size_t i = 0;
    while (i < lineText.size() && units < character) {
        const int n = SequenceLength(static_cast<unsigned char>(lineText[i]));
        units += n == 4 ? 2 : 1; // a supplementary character is a surrogate pair
        i = std::min(lineText.size(), i + n);
    }
    return begin + static_cast<uint32_t>(i);
}

Position PositionOf(const frontend::SourceFile& file, uint32_t offset, PositionEncoding encoding) {
    const std::string_view text = file.Text();
    offset = std::min(offset, static_cast<uint32_t>(text.size()));
    const frontend::LineColumn at = file.Position(offset);
    const std::string_view lineText = file.Line(at.line);
    const auto begin = static_cast<uint32_t>(lineText.data() - text.data());
    const uint32_t bytes = std::min<uint32_t>(offset - begin, lineText.size());
    uint32_t character = bytes;
    if (encoding == PositionEncoding::Utf16) {
        character = 0;
        for (size_t i = 0; i < bytes;) {
            const int n = SequenceLength(static_cast<unsigned char>(lineText[i]));
            character += n == 4 ? 2 : 1;
            i += n;
        }
    }
    return {at.line - 1, character};
}

} // namespace aether::driver::lsp
