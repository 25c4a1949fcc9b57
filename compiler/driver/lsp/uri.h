// `file:` URIs, as LSP names documents, and the paths they stand for (RFC 8089; percent
// escapes decoded, and written for every byte outside the unreserved set and '/').
#pragma once

#include <optional>
#include <string>

namespace aether::driver::lsp {

// The path of a `file:` URI, or none for another scheme or a malformed escape.
std::optional<std::string> PathFromUri(const std::string& uri);

std::string UriFromPath(const std::string& path);

} // namespace aether::driver::lsp
