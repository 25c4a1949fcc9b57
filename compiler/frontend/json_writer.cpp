#include "frontend/json_writer.h"

#include <ostream>

namespace aether::frontend {

void WriteJsonString(std::string_view s, std::ostream& out) {
    static const char* kHex = "0123456789abcdef";
    out << '"';
    for (const char c : s) {
        const auto u = static_cast<unsigned char>(c);
        switch (c) {
        case '"':
            out << "\\\"";
            break;
        case '\\':
            out << "\\\\";
            break;
        case '\n':
            out << "\\n";
            break;
        case '\t':
            out << "\\t";
            break;
        default:
            if (u < 0x20 || u >= 0x80) {
                out << "\\u00" << kHex[u >> 4] << kHex[u & 15];
            } else {
                out << c;
            }
        }
    }
    out << '"';
}

} // namespace aether::frontend
