#include "frontend/token.h"

#include <array>
#include <string>

namespace aether::frontend {

namespace {

struct KindInfo {
    std::string_view description;
    bool isKeyword;
};

constexpr std::array kKinds = {
#define TOKEN(name, spelling) KindInfo{spelling, false},
#define KEYWORD(name, spelling) KindInfo{spelling, true},
#include "frontend/token_kinds.def"
#undef KEYWORD
#undef TOKEN
};

} // namespace

std::string_view Describe(TokenKind kind) {
    // Quoted forms are spelled out here once, so that messages read "expected ';'".
    static const auto kQuoted = [] {
        std::array<std::string, kKinds.size()> quoted;
        for (size_t i = 0; i < kKinds.size(); ++i) {
            const bool punctuation = i >= size_t(TokenKind::LParen);
            quoted[i] = punctuation ? "'" + std::string(kKinds[i].description) + "'"
                                    : std::string(kKinds[i].description);
        }
        return quoted;
    }();
    return kQuoted[size_t(kind)];
}

TokenKind KeywordOrIdentifier(std::string_view text) {
    // Keywords are the last entries of token_kinds.def.
    for (size_t i = size_t(TokenKind::KwAs); i < kKinds.size(); ++i) {
        if (kKinds[i].description == text) {
            return TokenKind(i);
        }
    }
    return TokenKind::Identifier;
}

} // namespace aether::frontend
