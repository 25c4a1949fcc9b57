// What produced a derivation, for `aethc explain --trace`: while a DerivationTrace is installed
// on a thread (TraceScope), the simplifier records every rule that fires, the inverter every
// pattern it applies and the density every matcher that recognizes a map, each under the
// phase its caller last began ("sample", "density", "inverse", "pdf"). Nothing is recorded,
// and nothing costs more than a thread-local load, where none is installed.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace aether::symbolic {

enum class TraceKind : uint8_t { Rule, Pattern, Matcher };
const char* Name(TraceKind kind); // "rule", "pattern", "matcher"

struct TraceStep {
    std::string phase;
    TraceKind kind;
    std::string name;
};

class DerivationTrace {
public:
    void BeginPhase(std::string phase) { phase_ = std::move(phase); }
    void Record(TraceKind kind, std::string name) {
        steps_.push_back({phase_, kind, std::move(name)});
    }
    const std::vector<TraceStep>& Steps() const { return steps_; }

    // The trace installed on this thread, null when none is.
    static DerivationTrace* Active();

private:
    friend class TraceScope;
    std::string phase_;
    std::vector<TraceStep> steps_;
};

// Installs a trace on this thread for its lifetime (the previous one after it).
class TraceScope {
public:
    explicit TraceScope(DerivationTrace& trace);
    ~TraceScope();
    TraceScope(const TraceScope&) = delete;
    TraceScope& operator=(const TraceScope&) = delete;

private:
    DerivationTrace* previous_;
};

// Records into the active trace, if any.
void Trace(TraceKind kind, const std::string& name);
void TracePhase(const std::string& phase);

} // namespace aether::symbolic
