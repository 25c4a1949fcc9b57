#include "frontend/diagnostics.h"

#include <array>

namespace aether::frontend {

namespace {

struct KindInfo {
    std::string_view code;
    Severity severity;
};

constexpr std::array kKinds = {
#define DIAGNOSTIC(name, code, severity) KindInfo{code, Severity::severity},
#include "frontend/diagnostic_codes.def"
#undef DIAGNOSTIC
};

} // namespace

std::string_view CodeOf(DiagnosticKind kind) {
    return kKinds[size_t(kind)].code;
}

Severity DefaultSeverity(DiagnosticKind kind) {
    return kKinds[size_t(kind)].severity;
}

std::string_view SeverityName(Severity severity) {
    switch (severity) {
    case Severity::Note:
        return "note";
    case Severity::Warning:
        return "warning";
    case Severity::Error:
        return "error";
    }
    return "error";
}

Diagnostic& DiagnosticEngine::Report(DiagnosticKind kind, SourceRange range, std::string message) {
    const Severity severity = DefaultSeverity(kind);
    if (limitReached_) {
        discarded_ = Diagnostic{kind, severity, range, std::move(message), {}};
        return discarded_;
    }
    if (severity == Severity::Error) {
        ++errorCount_;
    } else if (severity == Severity::Warning) {
        ++warningCount_;
    }
    diagnostics_.push_back(Diagnostic{kind, severity, range, std::move(message), {}});
    if (severity == Severity::Error && errorLimit_ != 0 && errorCount_ >= errorLimit_) {
        limitReached_ = true;
        Diagnostic stop{DiagnosticKind::TooManyErrors,
                        Severity::Note,
                        range,
                        "too many errors emitted, stopping now (--error-limit="
                            + std::to_string(errorLimit_) + ")",
                        {}};
        stop.hasLocation = false;
        // The error itself must stay the one that callers attach notes to.
        diagnostics_.insert(diagnostics_.end(), std::move(stop));
        return diagnostics_[diagnostics_.size() - 2];
    }
    return diagnostics_.back();
}

Diagnostic& DiagnosticEngine::ReportGlobal(DiagnosticKind kind, std::string message) {
    Diagnostic& d = Report(kind, SourceRange{}, std::move(message));
    d.hasLocation = false;
    return d;
}

} // namespace aether::frontend
