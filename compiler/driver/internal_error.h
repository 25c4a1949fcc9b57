// The internal-error channel: a failure inside aethc is reported as a bug (exit code 3),
// never confused with a diagnostic about the user's input (exit code 1).
#pragma once

#include <functional>
#include <iosfwd>

namespace aether::driver {

// Runs `body`; an exception escaping it is reported on `err` as an internal compiler error.
int RunGuarded(const std::function<int()>& body, std::ostream& err);

} // namespace aether::driver
