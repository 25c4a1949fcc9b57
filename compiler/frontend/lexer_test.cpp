#include "frontend/lexer.h"

#include <catch2/catch.hpp>

#include <memory>
#include <string>
#include <vector>

using namespace aether::frontend;

namespace {

struct Lexed {
    std::unique_ptr<SourceManager> sources; // the tokens' text points into it
    std::vector<Token> tokens;
    std::vector<DiagnosticKind> errors;
};

Lexed LexString(const std::string& text) {
    auto sm = std::make_unique<SourceManager>();
    DiagnosticEngine diags(0);
    const SourceFile& f = sm->AddFile("t.aeth", text);
    Lexed result{std::move(sm), Lex(f, diags), {}};
    for (const Diagnostic& d : diags.Diagnostics()) {
        result.errors.push_back(d.kind);
    }
    return result;
}

std::vector<TokenKind> Kinds(const std::string& text) {
    std::vector<TokenKind> kinds;
    for (const Token& t : LexString(text).tokens) {
        kinds.push_back(t.kind);
    }
    return kinds;
}

using K = TokenKind;

} // namespace

TEST_CASE("keywords, names and punctuation lex with maximal munch", "[frontend][lexer]") {
    CHECK(Kinds("let x->y <= z += 1;")
          == std::vector<K>{K::KwLet, K::Identifier, K::Arrow, K::Identifier, K::LessEqual,
                            K::Identifier, K::PlusAssign, K::IntLiteral, K::Semicolon,
                            K::EndOfFile});
    CHECK(Kinds("a&&b||!c")
          == std::vector<K>{K::Identifier, K::AndAnd, K::Identifier, K::OrOr, K::Bang,
                            K::Identifier, K::EndOfFile});
    CHECK(Kinds("strategy_x constant")
          == std::vector<K>{K::Identifier, K::KwConstant, K::EndOfFile});
}

TEST_CASE("a dot after digits is a decimal point only before a digit", "[frontend][lexer]") {
    CHECK(Kinds("0 .. 10")
          == std::vector<K>{K::IntLiteral, K::DotDot, K::IntLiteral, K::EndOfFile});
    CHECK(Kinds("0..10") == std::vector<K>{K::IntLiteral, K::DotDot, K::IntLiteral, K::EndOfFile});
    CHECK(Kinds("1.5 2e-3 3E+4 7")
          == std::vector<K>{K::FloatLiteral, K::FloatLiteral, K::FloatLiteral, K::IntLiteral,
                            K::EndOfFile});
    CHECK(Kinds("u.x") == std::vector<K>{K::Identifier, K::Dot, K::Identifier, K::EndOfFile});
}

TEST_CASE("comments vanish and doc comments become tokens", "[frontend][lexer]") {
    CHECK(Kinds("a // c\n/* b\n c */ b")
          == std::vector<K>{K::Identifier, K::Identifier, K::EndOfFile});
    CHECK(Kinds("/// doc\nfn") == std::vector<K>{K::DocComment, K::KwFn, K::EndOfFile});
    CHECK(Kinds("//// not doc\nfn") == std::vector<K>{K::KwFn, K::EndOfFile});
    const Lexed l = LexString("/// résumé\n// ok: ünïcode\n\"π\"");
    CHECK(l.errors.empty());
}

TEST_CASE("token ranges cover their spelling", "[frontend][lexer]") {
    const Lexed l = LexString("  cos_theta >= 0.25");
    REQUIRE(l.tokens.size() == 4);
    CHECK(l.tokens[0].range.begin.offset == 2);
    CHECK(l.tokens[0].range.end == 11);
    CHECK(l.tokens[1].text == ">=");
    CHECK(l.tokens[2].text == "0.25");
    CHECK(l.tokens[3].range.begin.offset == 19);
}

TEST_CASE("malformed input is diagnosed and skipped", "[frontend][lexer]") {
    using D = DiagnosticKind;
    CHECK(LexString("a # b").errors == std::vector<D>{D::InvalidCharacter});
    CHECK(LexString("a & b").errors == std::vector<D>{D::InvalidCharacter});
    CHECK(LexString("a \x01 b").errors == std::vector<D>{D::InvalidCharacter});
    CHECK(LexString("/* never closed").errors == std::vector<D>{D::UnterminatedBlockComment});
    CHECK(LexString("\"never closed\nx").errors == std::vector<D>{D::UnterminatedString});
    CHECK(LexString("\"bad \\q\"").errors == std::vector<D>{D::InvalidEscape});
    CHECK(LexString(std::string("a\0b", 3)).errors == std::vector<D>{D::NulCharacter});
    CHECK(LexString("caf\xc3\xa9").errors == std::vector<D>{D::NonAsciiCharacter});
    CHECK(LexString("x \xff y").errors == std::vector<D>{D::InvalidUtf8});
    CHECK(LexString("// \xc0\xaf overlong").errors == std::vector<D>{D::InvalidUtf8});
    CHECK(LexString("1e").errors == std::vector<D>{D::MalformedNumber});
    CHECK(LexString("12abc").errors == std::vector<D>{D::MalformedNumber});
    CHECK(LexString("99999999999999999999").errors == std::vector<D>{D::IntegerTooLarge});
    // A bad character becomes one Invalid token, and the tokens after it are still there.
    CHECK(Kinds("a # b") == std::vector<K>{K::Identifier, K::Invalid, K::Identifier, K::EndOfFile});
}
