#include "driver/lsp/json_rpc.h"

#include <cctype>
#include <charconv>
#include <istream>
#include <ostream>
#include <string_view>

namespace aether::driver::lsp {

namespace {

// A body larger than this is refused unread: no .aeth document comes near it.
constexpr size_t kMaxBodyBytes = size_t(256) << 20;

bool ReadHeaderLine(std::istream& in, std::string& line) {
    line.clear();
    char c;
    while (in.get(c)) {
        if (c == '\n') {
            if (!line.empty() && line.back() == '\r') {
                line.pop_back();
            }
            return true;
        }
        line += c;
        if (line.size() > 4096) {
            return true; // a runaway header: reported as malformed by the caller
        }
    }
    return !line.empty();
}

} // namespace

IncomingMessage ReadMessage(std::istream& in) {
    std::string line;
    long long length = -1;
    bool sawHeader = false;
    while (true) {
        if (!ReadHeaderLine(in, line)) {
            if (sawHeader) {
                return {IncomingMessage::Status::Malformed, {}, "input ended inside a header"};
            }
            return {};
        }
        if (line.empty()) {
            if (!sawHeader) {
                continue; // blank lines between messages
            }
            break;
        }
        sawHeader = true;
        // Found anywhere in the line, so that the reader gets back in step after a body that
        // was not framed as its header said.
        std::string lower = line;
        for (char& ch : lower) {
            ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
        }
        constexpr std::string_view kLength = "content-length:";
        const size_t at = lower.rfind(kLength);
        if (at == std::string::npos) {
            continue; // Content-Type and unknown headers carry nothing the server needs
        }
        std::string_view value = std::string_view(line).substr(at + kLength.size());
        while (!value.empty() && (value.front() == ' ' || value.front() == '\t')) {
            value.remove_prefix(1);
        }
        long long n = -1;
        const auto [end, ec] = std::from_chars(value.data(), value.data() + value.size(), n);
        length = ec == std::errc() && end == value.data() + value.size() ? n : -1;
    }
    if (length < 0) {
        return {IncomingMessage::Status::Malformed,
                {},
                "a message header without a valid Content-Length"};
    }
    if (static_cast<unsigned long long>(length) > kMaxBodyBytes) {
        in.ignore(length);
        return {IncomingMessage::Status::Malformed, {}, "a message body over 256 MiB"};
    }
    std::string body(static_cast<size_t>(length), '\0');
    in.read(body.data(), length);
    if (in.gcount() != length) {
        return {IncomingMessage::Status::Malformed, {}, "input ended inside a message body"};
    }
    Json json = Json::parse(body, nullptr, /*allow_exceptions=*/false);
    if (json.is_discarded()) {
        return {IncomingMessage::Status::Malformed, {}, "a message body that is not JSON"};
    }
    return {IncomingMessage::Status::Message, std::move(json), {}};
}

void WriteMessage(const Json& body, std::ostream& out) {
    // Invalid UTF-8 from a document's text is replaced, never a reason to fail.
    const std::string text = body.dump(-1, ' ', false, Json::error_handler_t::replace);
    out << "Content-Length: " << text.size() << "\r\n\r\n" << text << std::flush;
}

Json ErrorResponse(const Json& id, ErrorCode code, const std::string& message) {
    return {{"jsonrpc", "2.0"},
            {"id", id},
            {"error", {{"code", static_cast<int>(code)}, {"message", message}}}};
}

} // namespace aether::driver::lsp
