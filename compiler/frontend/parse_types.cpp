// Types: names, arrays, tuples and callable types (grammar/aeth.ebnf, "types").
#include "frontend/parser_impl.h"

#include <charconv>

namespace aether::frontend {

TypePtr Parser::ParseType() {
    Nesting nesting(*this);
    if (!nesting.Ok()) {
        return nullptr;
    }
    const SourceLoc begin = BeginOfCurrent();
    switch (Peek().kind) {
    case TokenKind::Identifier: {
        const Token& t = Advance();
        return std::make_unique<NamedType>(t.range, Identifier{std::string(t.text), t.range});
    }
    case TokenKind::LBracket: {
        Advance();
        auto array = std::make_unique<ArrayType>(SourceRange{});
        array->element = ParseType();
        if (!array->element) {
            return nullptr;
        }
        if (Accept(TokenKind::Semicolon)) {
            auto size = Expect(TokenKind::IntLiteral, "for the size of the array type");
            if (!size) {
                return nullptr;
            }
            uint64_t n = 0;
            std::from_chars(size->text.data(), size->text.data() + size->text.size(), n);
            array->size = n;
        }
        if (!Expect(TokenKind::RBracket, "to end the array type")) {
            return nullptr;
        }
        array->range = From(begin);
        return array;
    }
    case TokenKind::LParen: {
        Advance();
        auto tuple = std::make_unique<TupleType>(SourceRange{});
        do {
            auto element = ParseType();
            if (!element) {
                return nullptr;
            }
            tuple->elements.push_back(std::move(element));
        } while (Accept(TokenKind::Comma) && !At(TokenKind::RParen));
        if (!Expect(TokenKind::RParen, "to end the tuple type")) {
            return nullptr;
        }
        tuple->range = From(begin);
        if (tuple->elements.size() < 2) {
            diags_.Report(DiagnosticKind::ExpectedToken, tuple->range,
                          "expected ',' in the tuple type: a tuple has at least two elements");
            return nullptr;
        }
        return tuple;
    }
    case TokenKind::KwFn:
    case TokenKind::KwStrategy: {
        auto callable = std::make_unique<CallableType>(SourceRange{}, At(TokenKind::KwStrategy));
        Advance();
        if (!Expect(TokenKind::LParen, "to begin the parameter types")) {
            return nullptr;
        }
        while (!At(TokenKind::RParen)) {
            auto parameter = ParseType();
            if (!parameter) {
                return nullptr;
            }
            callable->parameters.push_back(std::move(parameter));
            if (!Accept(TokenKind::Comma)) {
                break;
            }
        }
        if (!Expect(TokenKind::RParen, "to end the parameter types")
            || !Expect(TokenKind::Arrow, "and the result type")) {
            return nullptr;
        }
        callable->result = ParseType();
        if (!callable->result) {
            return nullptr;
        }
        callable->range = From(begin);
        return callable;
    }
    default:
        ReportAtCurrent(DiagnosticKind::ExpectedType, "expected a type" + Found());
        return nullptr;
    }
}

} // namespace aether::frontend
