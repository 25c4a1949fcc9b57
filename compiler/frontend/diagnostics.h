// Diagnostics about the user's program: what is wrong, where (a source range), a stable code,
// and notes pointing at related places. Internal compiler errors never go through here.
#pragma once

#include "frontend/source_manager.h"

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace aether::frontend {

enum class Severity : uint8_t { Note, Warning, Error };

enum class DiagnosticKind : uint16_t {
#define DIAGNOSTIC(name, code, severity) name,
#include "frontend/diagnostic_codes.def"
#undef DIAGNOSTIC
};

std::string_view CodeOf(DiagnosticKind kind); // e.g. "E0201"
Severity DefaultSeverity(DiagnosticKind kind);
std::string_view SeverityName(Severity severity); // "error", "warning", "note"

struct DiagnosticNote {
    SourceRange range;
    std::string message;
};

struct Diagnostic {
    DiagnosticKind kind;
    Severity severity;
    SourceRange range;
    std::string message;
    std::vector<DiagnosticNote> notes;
    // False for diagnostics about the whole run (e.g. an unreadable file): no source line.
    bool hasLocation = true;
};

// Collects the diagnostics of one aethc run, in the order they are reported, and stops
// accepting errors once the error limit is reached (0: no limit).
class DiagnosticEngine {
public:
    explicit DiagnosticEngine(uint32_t errorLimit = 20) : errorLimit_(errorLimit) {}

    // Reports a diagnostic and returns it so that notes can be attached; the reference is
    // valid until the next Report.
    Diagnostic& Report(DiagnosticKind kind, SourceRange range, std::string message);
    // Reports a diagnostic that has no place in a source file.
    Diagnostic& ReportGlobal(DiagnosticKind kind, std::string message);

    // True once the error limit has been reached: producers should stop.
    bool LimitReached() const { return limitReached_; }
    uint32_t ErrorCount() const { return errorCount_; }
    uint32_t WarningCount() const { return warningCount_; }
    const std::vector<Diagnostic>& Diagnostics() const { return diagnostics_; }

private:
    uint32_t errorLimit_;
    uint32_t errorCount_ = 0;
    uint32_t warningCount_ = 0;
    bool limitReached_ = false;
    // Where diagnostics past the limit go: a discarded one still needs a home for notes.
    Diagnostic discarded_;
    std::vector<Diagnostic> diagnostics_;
};

} // namespace aether::frontend
