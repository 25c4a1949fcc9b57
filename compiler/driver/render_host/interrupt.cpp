#include "driver/render_host/interrupt.h"

#include <signal.h>

namespace aether::driver {

namespace {

// Lock-free, hence safe to store to from a signal handler.
std::atomic<bool> interrupted{false};
static_assert(std::atomic<bool>::is_always_lock_free);

struct sigaction previous;
bool installed = false;

void OnInterrupt(int) {
    interrupted.store(true, std::memory_order_relaxed);
}

} // namespace

InterruptScope::InterruptScope() {
    interrupted.store(false);
    // A process started with SIGINT ignored (`nohup`, a background job of a shell without job
    // control) keeps ignoring it.
    sigaction(SIGINT, nullptr, &previous);
    installed = previous.sa_handler != SIG_IGN;
    if (!installed) {
        return;
    }
    struct sigaction action = {};
    action.sa_handler = OnInterrupt;
    sigemptyset(&action.sa_mask);
    // Back to the default disposition once it has fired: a second Ctrl-C does not wait.
    action.sa_flags = SA_RESETHAND;
    sigaction(SIGINT, &action, nullptr);
}

InterruptScope::~InterruptScope() {
    if (installed) {
        sigaction(SIGINT, &previous, nullptr);
    }
}

const std::atomic<bool>& InterruptScope::Flag() {
    return interrupted;
}

} // namespace aether::driver
