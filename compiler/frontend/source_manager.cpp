#include "frontend/source_manager.h"

#include <algorithm>

namespace aether::frontend {

SourceFile::SourceFile(FileId id, std::string name, std::string text)
    : id_(id), name_(std::move(name)), text_(std::move(text)) {
    lineStarts_.push_back(0);
    for (uint32_t i = 0; i < text_.size(); ++i) {
        if (text_[i] == '\n') {
            lineStarts_.push_back(i + 1);
        }
    }
}

LineColumn SourceFile::Position(uint32_t offset) const {
    const auto next = std::upper_bound(lineStarts_.begin(), lineStarts_.end(), offset);
    const auto line = static_cast<uint32_t>(next - lineStarts_.begin());
    return {line, offset - lineStarts_[line - 1] + 1};
}

std::string_view SourceFile::Line(uint32_t line) const {
    if (line == 0 || line > lineStarts_.size()) {
        return {};
    }
    const uint32_t begin = lineStarts_[line - 1];
    uint32_t end = line < lineStarts_.size() ? lineStarts_[line] : uint32_t(text_.size());
    while (end > begin && (text_[end - 1] == '\n' || text_[end - 1] == '\r')) {
        --end;
    }
    return std::string_view(text_).substr(begin, end - begin);
}

const SourceFile& SourceManager::AddFile(std::string name, std::string text) {
    const auto id = static_cast<FileId>(files_.size());
    files_.push_back(std::make_unique<SourceFile>(id, std::move(name), std::move(text)));
    return *files_.back();
}

} // namespace aether::frontend
