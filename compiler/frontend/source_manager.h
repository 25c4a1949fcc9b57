// Source files and positions in them. Every AST node and diagnostic carries a SourceRange;
// line and column are computed on demand from a per-file table of line starts.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace aether::frontend {

using FileId = uint32_t;

// A byte offset into one file. Columns count bytes from 1 (the source is ASCII outside
// comments and strings; other bytes are diagnosed by the lexer).
struct SourceLoc {
    FileId file = 0;
    uint32_t offset = 0;
};

// The half-open byte range [begin, end) of one file.
struct SourceRange {
    SourceLoc begin;
    uint32_t end = 0;

    static SourceRange Between(SourceLoc b, uint32_t e) { return {b, e}; }
    static SourceRange Point(SourceLoc at) { return {at, at.offset}; }
    SourceRange To(const SourceRange& last) const { return {begin, last.end}; }
};

struct LineColumn {
    uint32_t line = 1;   // 1-based
    uint32_t column = 1; // 1-based, in bytes
};

class SourceFile {
public:
    SourceFile(FileId id, std::string name, std::string text);

    FileId Id() const { return id_; }
    const std::string& Name() const { return name_; }
    std::string_view Text() const { return text_; }
    LineColumn Position(uint32_t offset) const;
    // The text of a 1-based line without its line terminator.
    std::string_view Line(uint32_t line) const;

private:
    FileId id_;
    std::string name_;
    std::string text_;
    std::vector<uint32_t> lineStarts_;
};

class SourceManager {
public:
    // Adds a file whose contents are already in memory (tests, stdin, generated code).
    const SourceFile& AddFile(std::string name, std::string text);
    const SourceFile& File(FileId id) const { return *files_.at(id); }

private:
    std::vector<std::unique_ptr<SourceFile>> files_;
};

} // namespace aether::frontend
