// Tokens produced by the lexer: a kind and the source range of its spelling.
#pragma once

#include "frontend/source_manager.h"

#include <cstdint>
#include <string_view>

namespace aether::frontend {

enum class TokenKind : uint8_t {
#define TOKEN(name, spelling) name,
#define KEYWORD(name, spelling) name,
#include "frontend/token_kinds.def"
#undef KEYWORD
#undef TOKEN
};

// How a token kind is named in diagnostics: "';'" for punctuation, "identifier" otherwise.
std::string_view Describe(TokenKind kind);
// The keyword spelled `text`, or Identifier when `text` is not a keyword.
TokenKind KeywordOrIdentifier(std::string_view text);

struct Token {
    TokenKind kind = TokenKind::EndOfFile;
    SourceRange range;
    std::string_view text; // the spelling, a view into the source file

    bool Is(TokenKind k) const { return kind == k; }
};

} // namespace aether::frontend
