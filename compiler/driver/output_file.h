// Writing generated files so that a reader never sees a half-written one: the content goes to
// a temporary name in the same directory, which is then renamed over the target.
#pragma once

#include <optional>
#include <string>

namespace aether::driver {

// Returns the reason on failure.
std::optional<std::string> WriteFileAtomically(const std::string& path, const std::string& content);

} // namespace aether::driver
