// The base protocol of the Language Server Protocol: messages framed by a `Content-Length`
// header (bytes) and a blank line, carrying JSON-RPC 2.0 bodies.
#pragma once

#include "driver/lsp/json_value.h"

#include <nlohmann/json.hpp>

#include <iosfwd>
#include <string>

namespace aether::driver::lsp {

// JSON-RPC and LSP error codes.
enum class ErrorCode : int {
    ParseError = -32700,
    InvalidRequest = -32600,
    MethodNotFound = -32601,
    InvalidParams = -32602,
    InternalError = -32603,
    ServerNotInitialized = -32002,
    RequestFailed = -32803,
};

struct IncomingMessage {
    enum class Status { Message, Malformed, End };
    Status status = Status::End;
    Json body;          // for Message
    std::string reason; // for Malformed
};

// Reads one message. A header or body that cannot be read is Malformed (the stream stays in
// step at the next header, so the server can answer and go on); End at the end of input.
IncomingMessage ReadMessage(std::istream& in);

void WriteMessage(const Json& body, std::ostream& out);

Json ErrorResponse(const Json& id, ErrorCode code, const std::string& message);

} // namespace aether::driver::lsp
