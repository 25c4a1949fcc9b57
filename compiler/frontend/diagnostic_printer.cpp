#include "frontend/diagnostic_printer.h"

#include "frontend/json_writer.h"

#include <algorithm>
#include <ostream>
#include <string>

namespace aether::frontend {

namespace {

const char* kBold = "\x1b[1m";
const char* kReset = "\x1b[0m";
const char* kGreen = "\x1b[1;32m";

const char* SeverityColor(Severity s) {
    switch (s) {
    case Severity::Error:
        return "\x1b[1;31m";
    case Severity::Warning:
        return "\x1b[1;35m";
    case Severity::Note:
        return "\x1b[1;36m";
    }
    return "";
}

// The source line of `range` with a caret under its first byte and ~ under the rest of it
// (up to the end of that line). Tabs in the line are repeated in the marker line, so the
// caret stays aligned whatever the tab width.
void PrintSnippet(const SourceFile& file, SourceRange range, TextStyle style, std::ostream& out) {
    const LineColumn at = file.Position(range.begin.offset);
    const std::string_view line = file.Line(at.line);
    out << line << '\n';
    std::string marker;
    const uint32_t column = std::min<uint32_t>(at.column, uint32_t(line.size()) + 1);
    for (uint32_t i = 1; i < column; ++i) {
        marker += line[i - 1] == '\t' ? '\t' : ' ';
    }
    marker += '^';
    const uint32_t lineEnd = range.begin.offset - (at.column - 1) + uint32_t(line.size());
    const uint32_t end = std::min(range.end, lineEnd);
    for (uint32_t offset = range.begin.offset + 1; offset < end; ++offset) {
        marker += '~';
    }
    out << (style.color ? kGreen : "") << marker << (style.color ? kReset : "") << '\n';
}

void PrintOne(const SourceManager& sources, bool hasLocation, SourceRange range, Severity severity,
              std::string_view message, std::string_view code, TextStyle style, std::ostream& out) {
    if (style.color) {
        out << kBold;
    }
    if (hasLocation) {
        const SourceFile& file = sources.File(range.begin.file);
        const LineColumn at = file.Position(range.begin.offset);
        out << file.Name() << ':' << at.line << ':' << at.column << ": ";
    } else {
        out << "aethc: ";
    }
    out << (style.color ? SeverityColor(severity) : "") << SeverityName(severity)
        << (style.color ? kReset : "") << (style.color ? kBold : "") << ": " << message;
    if (!code.empty()) {
        out << " [" << code << ']';
    }
    out << (style.color ? kReset : "") << '\n';
    if (hasLocation) {
        PrintSnippet(sources.File(range.begin.file), range, style, out);
    }
}

void WriteJsonLocation(const SourceManager& sources, bool hasLocation, SourceRange range,
                       std::ostream& out) {
    if (!hasLocation) {
        out << "\"file\": null";
        return;
    }
    const SourceFile& file = sources.File(range.begin.file);
    const LineColumn begin = file.Position(range.begin.offset);
    const LineColumn end = file.Position(std::max(range.end, range.begin.offset));
    out << "\"file\": ";
    WriteJsonString(file.Name(), out);
    out << ", \"line\": " << begin.line << ", \"column\": " << begin.column
        << ", \"end_line\": " << end.line << ", \"end_column\": " << end.column;
}

} // namespace

void PrintText(const std::vector<Diagnostic>& diagnostics, const SourceManager& sources,
               TextStyle style, std::ostream& out) {
    for (const Diagnostic& d : diagnostics) {
        PrintOne(sources, d.hasLocation, d.range, d.severity, d.message, CodeOf(d.kind), style,
                 out);
        for (const DiagnosticNote& note : d.notes) {
            PrintOne(sources, true, note.range, Severity::Note, note.message, "", style, out);
        }
    }
}

void PrintJson(const std::vector<Diagnostic>& diagnostics, const SourceManager& sources,
               std::ostream& out) {
    out << "{\"diagnostics\": [";
    for (size_t i = 0; i < diagnostics.size(); ++i) {
        const Diagnostic& d = diagnostics[i];
        out << (i ? ",\n  " : "\n  ") << "{\"severity\": \"" << SeverityName(d.severity)
            << "\", \"code\": \"" << CodeOf(d.kind) << "\", ";
        WriteJsonLocation(sources, d.hasLocation, d.range, out);
        out << ", \"message\": ";
        WriteJsonString(d.message, out);
        out << ", \"notes\": [";
        for (size_t j = 0; j < d.notes.size(); ++j) {
            out << (j ? ", " : "") << '{';
            WriteJsonLocation(sources, true, d.notes[j].range, out);
            out << ", \"message\": ";
            WriteJsonString(d.notes[j].message, out);
            out << '}';
        }
        out << "]}";
    }
    out << (diagnostics.empty() ? "]}\n" : "\n]}\n");
}

} // namespace aether::frontend
