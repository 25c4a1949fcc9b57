// An error in what the user gave `aethc render` or in their environment (a compiler that
// cannot be run, an unwritable cache, a parameter the integrator does not have), as opposed
// to a bug in aethc: reported as `aethc: error: <message>` with exit code 1.
#pragma once

#include <stdexcept>

namespace aether::driver {

class HostError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

} // namespace aether::driver
