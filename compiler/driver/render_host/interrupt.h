// Ctrl-C during a render: SIGINT sets a flag that the render loop polls, so the render stops
// within a moment and what it rendered can still be saved. The handler only sets the flag (all
// a signal handler may safely do); it is installed for one render and fires once, so a second
// SIGINT ends aethc at once, the default way.
#pragma once

#include <atomic>

namespace aether::driver {

class InterruptScope {
public:
    InterruptScope();  // installs the handler, clearing the flag
    ~InterruptScope(); // puts back whatever handled SIGINT before
    InterruptScope(const InterruptScope&) = delete;
    InterruptScope& operator=(const InterruptScope&) = delete;

    static const std::atomic<bool>& Flag();
};

} // namespace aether::driver
