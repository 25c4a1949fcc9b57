#include "symbolic/trace.h"

namespace aether::symbolic {

namespace {

thread_local DerivationTrace* active = nullptr;

} // namespace

const char* Name(TraceKind kind) {
    switch (kind) {
    case TraceKind::Rule:
        return "rule";
    case TraceKind::Pattern:
        return "pattern";
    case TraceKind::Matcher:
        return "matcher";
    }
    return "?";
}

DerivationTrace* DerivationTrace::Active() {
    return active;
}

TraceScope::TraceScope(DerivationTrace& trace) : previous_(active) {
    active = &trace;
}

TraceScope::~TraceScope() {
    active = previous_;
}

void Trace(TraceKind kind, const std::string& name) {
    if (active) {
        active->Record(kind, name);
    }
}

void TracePhase(const std::string& phase) {
    if (active) {
        active->BeginPhase(phase);
    }
}

} // namespace aether::symbolic
