// JSON string literals for the machine-readable outputs of aethc (diagnostics, explain).
#pragma once

#include <iosfwd>
#include <string_view>

namespace aether::frontend {

// Writes `s` as a JSON string literal. User text may not be valid UTF-8, so every byte outside
// printable ASCII is escaped as the code point of the same value.
void WriteJsonString(std::string_view s, std::ostream& out);

} // namespace aether::frontend
