// The JSON value type of the server's messages, declared only: nlohmann/json.hpp is costly to
// compile, so only the files that build or read messages include it (json_rpc.h).
#pragma once

#include <nlohmann/json_fwd.hpp>

namespace aether::driver::lsp {

using Json = nlohmann::json;

} // namespace aether::driver::lsp
