// What aethc knows about where its output goes.
#pragma once

namespace aether::driver {

// Colour diagnostics only on a terminal, and only if the user has not opted out (NO_COLOR,
// see no-color.org).
bool UseColorOnStderr();

} // namespace aether::driver
