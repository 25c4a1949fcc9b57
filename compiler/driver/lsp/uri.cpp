#include "driver/lsp/uri.h"

#include <cctype>
#include <filesystem>

namespace aether::driver::lsp {

namespace {

int HexValue(char c) {
    if (c >= '0' && c <= '9') {
        return c - '0';
    }
    c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return c >= 'a' && c <= 'f' ? c - 'a' + 10 : -1;
}

} // namespace

std::optional<std::string> PathFromUri(const std::string& uri) {
    constexpr std::string_view kScheme = "file://";
    if (uri.size() < kScheme.size() || uri.compare(0, kScheme.size(), kScheme) != 0) {
        return std::nullopt;
    }
    // file:///path (empty authority) or file://localhost/path.
    std::string_view rest = std::string_view(uri).substr(kScheme.size());
    if (rest.starts_with("localhost/")) {
        rest.remove_prefix(std::string_view("localhost").size());
    }
    if (!rest.starts_with('/')) {
        return std::nullopt;
    }
    std::string path;
    for (size_t i = 0; i < rest.size(); ++i) {
        if (rest[i] != '%') {
            path += rest[i];
            continue;
        }
        if (i + 2 >= rest.size() || HexValue(rest[i + 1]) < 0 || HexValue(rest[i + 2]) < 0) {
            return std::nullopt;
        }
        const char byte = static_cast<char>(HexValue(rest[i + 1]) * 16 + HexValue(rest[i + 2]));
        if (byte == '\0') {
            return std::nullopt;
        }
        path += byte;
        i += 2;
    }
    return std::filesystem::path(path).lexically_normal().string();
}

std::string UriFromPath(const std::string& path) {
    std::string absolute = path;
    std::error_code ec;
    if (const auto p = std::filesystem::absolute(path, ec); !ec) {
        absolute = p.lexically_normal().string();
    }
    static constexpr char kHex[] = "0123456789ABCDEF";
    std::string uri = "file://";
    for (const char c : absolute) {
        const auto b = static_cast<unsigned char>(c);
        if (std::isalnum(b) || c == '/' || c == '-' || c == '.' || c == '_' || c == '~') {
            uri += c;
        } else {
            uri += '%';
            uri += kHex[b >> 4];
            uri += kHex[b & 15];
        }
    }
    return uri;
}

} // namespace aether::driver::lsp
