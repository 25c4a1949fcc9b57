#include "frontend/lexer.h"

#include <charconv>
#include <cstdint>
#include <optional>
#include <string>

namespace aether::frontend {

namespace {

bool IsDigit(char c) {
    return c >= '0' && c <= '9';
}
bool IsIdentStart(char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_';
}
bool IsIdentChar(char c) {
    return IsIdentStart(c) || IsDigit(c);
}

// Length of the well-formed UTF-8 sequence starting at text[i] (a byte >= 0x80), or 0 if the
// bytes there are not one (overlong forms and surrogates included).
size_t Utf8SequenceLength(std::string_view text, size_t i) {
    const auto b0 = static_cast<unsigned char>(text[i]);
    size_t n;
    uint32_t min;
    if ((b0 & 0xE0) == 0xC0) {
        n = 2, min = 0x80;
    } else if ((b0 & 0xF0) == 0xE0) {
        n = 3, min = 0x800;
    } else if ((b0 & 0xF8) == 0xF0) {
        n = 4, min = 0x10000;
    } else {
        return 0;
    }
    if (i + n > text.size()) {
        return 0;
    }
    uint32_t cp = b0 & (0x7F >> n);
    for (size_t k = 1; k < n; ++k) {
        const auto b = static_cast<unsigned char>(text[i + k]);
        if ((b & 0xC0) != 0x80) {
            return 0;
        }
        cp = (cp << 6) | (b & 0x3F);
    }
    if (cp < min || cp > 0x10FFFF || (cp >= 0xD800 && cp <= 0xDFFF)) {
        return 0;
    }
    return n;
}

class Lexer {
public:
    Lexer(const SourceFile& file, DiagnosticEngine& diags)
        : file_(file), text_(file.Text()), diags_(diags) {}

    std::vector<Token> Run() {
        std::vector<Token> tokens;
        tokens.reserve(text_.size() / 4 + 1);
        while (true) {
            SkipTrivia();
            if (pos_ >= text_.size() || diags_.LimitReached()) {
                break;
            }
            if (auto t = LexToken()) {
                tokens.push_back(*t);
            }
        }
        tokens.push_back(Make(TokenKind::EndOfFile, uint32_t(text_.size())));
        return tokens;
    }

private:
    SourceRange Range(size_t begin, size_t end) const {
        return {SourceLoc{file_.Id(), uint32_t(begin)}, uint32_t(end)};
    }
    Token Make(TokenKind kind, size_t begin) const {
        return {kind, Range(begin, pos_), text_.substr(begin, pos_ - begin)};
    }
    char Peek(size_t ahead = 0) const {
        return pos_ + ahead < text_.size() ? text_[pos_ + ahead] : '\0';
    }
    bool AtEnd() const { return pos_ >= text_.size(); }

    // Inside comments and strings any valid UTF-8 is fine; NUL and broken UTF-8 are reported
    // (and skipped over).
    void SkipTextByte() {
        const auto c = static_cast<unsigned char>(text_[pos_]);
        if (c == 0) {
            diags_.Report(DiagnosticKind::NulCharacter, Range(pos_, pos_ + 1),
                          "null character in source file");
            ++pos_;
        } else if (c >= 0x80) {
            const size_t n = Utf8SequenceLength(text_, pos_);
            if (n == 0) {
                SkipInvalidUtf8();
            } else {
                pos_ += n;
            }
        } else {
            ++pos_;
        }
    }

    // One diagnostic for a run of non-ASCII bytes that do not form UTF-8 sequences.
    void SkipInvalidUtf8() {
        const size_t begin = pos_++;
        while (!AtEnd() && static_cast<unsigned char>(Peek()) >= 0x80
               && Utf8SequenceLength(text_, pos_) == 0) {
            ++pos_;
        }
        diags_.Report(DiagnosticKind::InvalidUtf8, Range(begin, pos_),
                      "invalid UTF-8 in source file");
    }

    void SkipTrivia() {
        while (!AtEnd()) {
            const char c = Peek();
            if (c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v') {
                ++pos_;
            } else if (c == '/' && Peek(1) == '/' && !(Peek(2) == '/' && Peek(3) != '/')) {
                while (!AtEnd() && Peek() != '\n') {
                    SkipTextByte();
                }
            } else if (c == '/' && Peek(1) == '*') {
                SkipBlockComment();
            } else {
                return;
            }
        }
    }

    void SkipBlockComment() {
        const size_t begin = pos_;
        pos_ += 2;
        while (!AtEnd()) {
            if (Peek() == '*' && Peek(1) == '/') {
                pos_ += 2;
                return;
            }
            SkipTextByte();
        }
        diags_.Report(DiagnosticKind::UnterminatedBlockComment, Range(begin, begin + 2),
                      "unterminated block comment");
    }

    std::optional<Token> LexToken() {
        const size_t begin = pos_;
        const char c = Peek();
        if (IsIdentStart(c)) {
            while (IsIdentChar(Peek())) {
                ++pos_;
            }
            Token t = Make(TokenKind::Identifier, begin);
            t.kind = KeywordOrIdentifier(t.text);
            return t;
        }
        if (IsDigit(c)) {
            return LexNumber(begin);
        }
        if (c == '"') {
            return LexString(begin);
        }
        if (c == '/' && Peek(1) == '/' && Peek(2) == '/') {
            while (!AtEnd() && Peek() != '\n') {
                SkipTextByte();
            }
            return Make(TokenKind::DocComment, begin);
        }
        if (auto kind = LexPunctuation()) {
            return Make(*kind, begin);
        }
        // Reported here; the parser skips Invalid tokens without reporting them again.
        ReportBadCharacter(begin);
        return Make(TokenKind::Invalid, begin);
    }

    std::optional<TokenKind> LexPunctuation() {
        const char c = Peek(), n = Peek(1);
        auto two = [&](TokenKind kind) {
            pos_ += 2;
            return kind;
        };
        auto one = [&](TokenKind kind) {
            pos_ += 1;
            return kind;
        };
        switch (c) {
        case '(':
            return one(TokenKind::LParen);
        case ')':
            return one(TokenKind::RParen);
        case '{':
            return one(TokenKind::LBrace);
        case '}':
            return one(TokenKind::RBrace);
        case '[':
            return one(TokenKind::LBracket);
        case ']':
            return one(TokenKind::RBracket);
        case ',':
            return one(TokenKind::Comma);
        case ';':
            return one(TokenKind::Semicolon);
        case ':':
            return one(TokenKind::Colon);
        case '@':
            return one(TokenKind::At);
        case '%':
            return one(TokenKind::Percent);
        case '.':
            return n == '.' ? two(TokenKind::DotDot) : one(TokenKind::Dot);
        case '+':
            return n == '=' ? two(TokenKind::PlusAssign) : one(TokenKind::Plus);
        case '-':
            return n == '>'   ? two(TokenKind::Arrow)
                   : n == '=' ? two(TokenKind::MinusAssign)
                              : one(TokenKind::Minus);
        case '*':
            return n == '=' ? two(TokenKind::StarAssign) : one(TokenKind::Star);
        case '/':
            return n == '=' ? two(TokenKind::SlashAssign) : one(TokenKind::Slash);
        case '!':
            return n == '=' ? two(TokenKind::NotEqual) : one(TokenKind::Bang);
        case '=':
            return n == '=' ? two(TokenKind::Equal) : one(TokenKind::Assign);
        case '<':
            return n == '=' ? two(TokenKind::LessEqual) : one(TokenKind::Less);
        case '>':
            return n == '=' ? two(TokenKind::GreaterEqual) : one(TokenKind::Greater);
        case '&':
            if (n == '&') {
                return two(TokenKind::AndAnd);
            }
            break;
        case '|':
            if (n == '|') {
                return two(TokenKind::OrOr);
            }
            break;
        default:
            break;
        }
        return std::nullopt;
    }

    void ReportBadCharacter(size_t begin) {
        const auto c = static_cast<unsigned char>(Peek());
        if (c == 0 || (c >= 0x80 && Utf8SequenceLength(text_, pos_) == 0)) {
            SkipTextByte(); // reports the NUL byte or the invalid UTF-8
        } else if (c >= 0x80) {
            pos_ += Utf8SequenceLength(text_, pos_);
            diags_.Report(DiagnosticKind::NonAsciiCharacter, Range(begin, pos_),
                          "non-ASCII character outside a comment or string; identifiers "
                          "and operators are ASCII");
        } else if (c == '&' || c == '|') {
            ++pos_;
            diags_.Report(DiagnosticKind::InvalidCharacter, Range(begin, pos_),
                          std::string("invalid character '") + char(c) + "'; did you mean '"
                              + char(c) + char(c) + "'?");
        } else {
            ++pos_;
            static const char* kHex = "0123456789abcdef";
            const std::string shown = c >= 0x20 && c < 0x7F
                                          ? std::string(1, char(c))
                                          : std::string{'\\', 'x', kHex[c >> 4], kHex[c & 15]};
            diags_.Report(DiagnosticKind::InvalidCharacter, Range(begin, pos_),
                          "invalid character '" + shown + "' in source file");
        }
    }

    Token LexNumber(size_t begin) {
        bool isFloat = false;
        while (IsDigit(Peek())) {
            ++pos_;
        }
        // "1..n" is a range: a '.' is a decimal point only when a digit follows it.
        if (Peek() == '.' && IsDigit(Peek(1))) {
            isFloat = true;
            ++pos_;
            while (IsDigit(Peek())) {
                ++pos_;
            }
        }
        if (Peek() == 'e' || Peek() == 'E') {
            const size_t sign = (Peek(1) == '+' || Peek(1) == '-') ? 1 : 0;
            if (IsDigit(Peek(1 + sign))) {
                isFloat = true;
                pos_ += 1 + sign;
                while (IsDigit(Peek())) {
                    ++pos_;
                }
            } else {
                pos_ += 1 + sign;
                diags_.Report(DiagnosticKind::MalformedNumber, Range(begin, pos_),
                              "exponent of a floating-point literal has no digits");
                return Make(isFloat ? TokenKind::FloatLiteral : TokenKind::IntLiteral, begin);
            }
        }
        if (IsIdentChar(Peek())) {
            const size_t suffix = pos_;
            while (IsIdentChar(Peek())) {
                ++pos_;
            }
            diags_.Report(DiagnosticKind::MalformedNumber, Range(suffix, pos_),
                          "invalid suffix '" + std::string(text_.substr(suffix, pos_ - suffix))
                              + "' on a numeric literal");
            Token t = Make(isFloat ? TokenKind::FloatLiteral : TokenKind::IntLiteral, begin);
            t.text = t.text.substr(0, suffix - begin);
            return t;
        }
        Token t = Make(isFloat ? TokenKind::FloatLiteral : TokenKind::IntLiteral, begin);
        if (!isFloat) {
            int64_t value;
            const auto [end, err] =
                std::from_chars(t.text.data(), t.text.data() + t.text.size(), value);
            if (err != std::errc()) {
                diags_.Report(DiagnosticKind::IntegerTooLarge, t.range,
                              "integer literal does not fit in 64 bits");
            }
        }
        return t;
    }

    Token LexString(size_t begin) {
        ++pos_; // opening quote
        while (!AtEnd() && Peek() != '"' && Peek() != '\n') {
            if (Peek() == '\\') {
                const char e = Peek(1);
                if (e == 'n' || e == 't' || e == '\\' || e == '"') {
                    pos_ += 2;
                    continue;
                }
                diags_.Report(DiagnosticKind::InvalidEscape, Range(pos_, pos_ + 2),
                              "invalid escape sequence in string literal; use \\n, \\t, \\\\ or "
                              "\\\"");
                ++pos_;
                continue;
            }
            SkipTextByte();
        }
        if (Peek() != '"') {
            diags_.Report(DiagnosticKind::UnterminatedString, Range(begin, begin + 1),
                          "unterminated string literal");
            return Make(TokenKind::Invalid, begin);
        }
        ++pos_; // closing quote
        return Make(TokenKind::StringLiteral, begin);
    }

    const SourceFile& file_;
    std::string_view text_;
    DiagnosticEngine& diags_;
    size_t pos_ = 0;
};

} // namespace

std::vector<Token> Lex(const SourceFile& file, DiagnosticEngine& diags) {
    return Lexer(file, diags).Run();
}

} // namespace aether::frontend
