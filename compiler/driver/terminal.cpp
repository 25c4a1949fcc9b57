#include "driver/terminal.h"

#include <unistd.h>

#include <cstdlib>

namespace aether::driver {

bool UseColorOnStderr() {
    return isatty(STDERR_FILENO) && std::getenv("NO_COLOR") == nullptr;
}

} // namespace aether::driver
