// Expressions: precedence climbing over the binary operators, then unary, postfix and primary
// expressions (grammar/aeth.ebnf, "expressions").
#include "frontend/parser_impl.h"

#include <charconv>

namespace aether::frontend {

namespace {

enum Precedence : int { kOr = 1, kAnd = 2, kCompare = 3, kAdditive = 4, kMultiplicative = 5 };

struct BinaryInfo {
    BinaryOp op;
    int precedence;
};

std::optional<BinaryInfo> BinaryOperator(TokenKind kind) {
    switch (kind) {
    case TokenKind::OrOr:
        return BinaryInfo{BinaryOp::Or, kOr};
    case TokenKind::AndAnd:
        return BinaryInfo{BinaryOp::And, kAnd};
    case TokenKind::Equal:
        return BinaryInfo{BinaryOp::Eq, kCompare};
    case TokenKind::NotEqual:
        return BinaryInfo{BinaryOp::Ne, kCompare};
    case TokenKind::Less:
        return BinaryInfo{BinaryOp::Lt, kCompare};
    case TokenKind::LessEqual:
        return BinaryInfo{BinaryOp::Le, kCompare};
    case TokenKind::Greater:
        return BinaryInfo{BinaryOp::Gt, kCompare};
    case TokenKind::GreaterEqual:
        return BinaryInfo{BinaryOp::Ge, kCompare};
    case TokenKind::Plus:
        return BinaryInfo{BinaryOp::Add, kAdditive};
    case TokenKind::Minus:
        return BinaryInfo{BinaryOp::Sub, kAdditive};
    case TokenKind::Star:
        return BinaryInfo{BinaryOp::Mul, kMultiplicative};
    case TokenKind::Slash:
        return BinaryInfo{BinaryOp::Div, kMultiplicative};
    case TokenKind::Percent:
        return BinaryInfo{BinaryOp::Rem, kMultiplicative};
    default:
        return std::nullopt;
    }
}

// The value of a string literal's spelling (quotes included), with escapes resolved. The
// lexer has already diagnosed bad escapes; they are kept as written.
std::string Unescape(std::string_view spelling) {
    std::string_view body = spelling.substr(1);
    if (!body.empty() && body.back() == '"') {
        body.remove_suffix(1);
    }
    std::string value;
    for (size_t i = 0; i < body.size(); ++i) {
        if (body[i] == '\\' && i + 1 < body.size()) {
            const char e = body[++i];
            value += e == 'n' ? '\n' : e == 't' ? '\t' : e;
        } else {
            value += body[i];
        }
    }
    return value;
}

} // namespace

ExprPtr Parser::ParseExpression() {
    return ParseBinary(kOr);
}

ExprPtr Parser::ParseBinary(int minPrecedence) {
    const SourceLoc begin = BeginOfCurrent();
    ExprPtr lhs = ParseUnary();
    if (!lhs) {
        return nullptr;
    }
    bool lhsIsComparison = false; // a comparison built in this loop, not parenthesized
    while (true) {
        const auto info = BinaryOperator(Peek().kind);
        if (!info || info->precedence < minPrecedence) {
            return lhs;
        }
        const Token& opToken = Advance();
        if (info->precedence == kCompare && lhsIsComparison && !Stopped()) {
            diags_.Report(DiagnosticKind::ChainedComparison, opToken.range,
                          "comparisons cannot be chained; combine them with '&&'");
        }
        ExprPtr rhs = ParseBinary(info->precedence + 1);
        if (!rhs) {
            return nullptr;
        }
        auto binary =
            std::make_unique<BinaryExpr>(From(begin), info->op, std::move(lhs), std::move(rhs));
        if (!CheckDepth(*binary, {binary->lhs.get(), binary->rhs.get()})) {
            return nullptr;
        }
        lhs = std::move(binary);
        lhsIsComparison = info->precedence == kCompare;
    }
}

ExprPtr Parser::ParseUnary() {
    Nesting nesting(*this);
    if (!nesting.Ok()) {
        return nullptr;
    }
    const SourceLoc begin = BeginOfCurrent();
    if (At(TokenKind::Minus) || At(TokenKind::Bang)) {
        const UnaryOp op = At(TokenKind::Minus) ? UnaryOp::Negate : UnaryOp::Not;
        Advance();
        ExprPtr operand = ParseUnary();
        if (!operand) {
            return nullptr;
        }
        auto unary = std::make_unique<UnaryExpr>(From(begin), op, std::move(operand));
        return CheckDepth(*unary, {unary->operand.get()}) ? std::move(unary) : nullptr;
    }
    if (Accept(TokenKind::KwConstant)) {
        ExprPtr operand = ParseUnary();
        if (!operand) {
            return nullptr;
        }
        auto constant = std::make_unique<ConstantExpr>(From(begin), std::move(operand));
        return CheckDepth(*constant, {constant->operand.get()}) ? std::move(constant) : nullptr;
    }
    ExprPtr primary = ParsePrimary();
    return primary ? ParsePostfix(std::move(primary)) : nullptr;
}

// `<` IDENT {`,` IDENT} `>` `(` after a callee: generic arguments, as in combine<power>(a, b).
// Comparisons do not chain, so `f < a > (b)` has no other valid reading.
bool Parser::AtGenericArguments() const {
    if (!At(TokenKind::Less) || !Peek(1).Is(TokenKind::Identifier)) {
        return false;
    }
    size_t i = 2;
    while (Peek(i).Is(TokenKind::Comma) && Peek(i + 1).Is(TokenKind::Identifier)) {
        i += 2;
    }
    return Peek(i).Is(TokenKind::Greater) && Peek(i + 1).Is(TokenKind::LParen);
}

ExprPtr Parser::ParsePostfix(ExprPtr base) {
    const SourceLoc begin = base->range.begin;
    while (true) {
        if (At(TokenKind::Dot)) {
            Advance();
            auto member = ExpectIdentifier("after '.'");
            if (!member) {
                return nullptr;
            }
            auto e = std::make_unique<MemberExpr>(From(begin), std::move(base), *member);
            if (!CheckDepth(*e, {e->base.get()})) {
                return nullptr;
            }
            base = std::move(e);
        } else if (At(TokenKind::LBracket)) {
            Nesting nesting(*this);
            if (!nesting.Ok()) {
                return nullptr;
            }
            Advance();
            ExprPtr index = ParseExpression();
            if (!index || !Expect(TokenKind::RBracket, "to end the index")) {
                return nullptr;
            }
            auto e = std::make_unique<IndexExpr>(From(begin), std::move(base), std::move(index));
            if (!CheckDepth(*e, {e->base.get(), e->index.get()})) {
                return nullptr;
            }
            base = std::move(e);
        } else if (At(TokenKind::LParen) || AtGenericArguments()) {
            Nesting nesting(*this);
            if (!nesting.Ok()) {
                return nullptr;
            }
            auto call = std::make_unique<CallExpr>(SourceRange{}, std::move(base));
            if (Accept(TokenKind::Less)) {
                do {
                    const Token& t = Advance();
                    call->genericArgs.push_back(Identifier{std::string(t.text), t.range});
                } while (Accept(TokenKind::Comma));
                Advance(); // '>', checked by AtGenericArguments
            }
            Advance(); // '('
            auto arguments = ParseArguments(TokenKind::RParen, "call");
            if (!arguments) {
                return nullptr;
            }
            call->arguments = std::move(*arguments);
            call->range = From(begin);
            uint32_t depth = call->callee->depth;
            for (const Argument& a : call->arguments) {
                depth = std::max(depth, a.value->depth);
            }
            call->depth = depth + 1;
            if (call->depth > limits_.maxExpressionDepth) {
                ReportTooDeep(call->range, "expressions are", limits_.maxExpressionDepth);
                return nullptr;
            }
            base = std::move(call);
        } else {
            return base;
        }
    }
}

std::optional<std::vector<Argument>> Parser::ParseArguments(TokenKind close,
                                                            std::string_view owner) {
    std::vector<Argument> arguments;
    bool sawNamed = false;
    while (!At(close)) {
        Argument argument;
        if (At(TokenKind::Identifier) && Peek(1).Is(TokenKind::Assign)) {
            const Token& name = Advance();
            Advance(); // '='
            argument.name = Identifier{std::string(name.text), name.range};
            sawNamed = true;
        } else if (sawNamed && !Stopped()) {
            diags_.Report(DiagnosticKind::PositionalAfterNamedArgument, Peek().range,
                          "positional arguments must come before named ones in a "
                              + std::string(owner));
        }
        argument.value = ParseExpression();
        if (!argument.value) {
            return std::nullopt;
        }
        arguments.push_back(std::move(argument));
        if (!Accept(TokenKind::Comma)) {
            break;
        }
    }
    if (!Expect(close, "to end the arguments of the " + std::string(owner))) {
        return std::nullopt;
    }
    return arguments;
}

ExprPtr Parser::ParsePrimary() {
    const Token& t = Peek();
    switch (t.kind) {
    case TokenKind::IntLiteral: {
        Advance();
        int64_t value = 0; // out-of-range literals were diagnosed by the lexer
        std::from_chars(t.text.data(), t.text.data() + t.text.size(), value);
        return std::make_unique<IntLiteralExpr>(t.range, value);
    }
    case TokenKind::FloatLiteral:
        Advance();
        return std::make_unique<FloatLiteralExpr>(t.range, std::string(t.text));
    case TokenKind::StringLiteral:
        Advance();
        return std::make_unique<StringLiteralExpr>(t.range, Unescape(t.text));
    case TokenKind::KwTrue:
    case TokenKind::KwFalse:
        Advance();
        return std::make_unique<BoolLiteralExpr>(t.range, t.Is(TokenKind::KwTrue));
    case TokenKind::Identifier:
        Advance();
        return std::make_unique<NameExpr>(t.range, std::string(t.text));
    case TokenKind::LParen:
        return ParseParenthesized();
    case TokenKind::LBracket:
        return ParseArrayLiteral();
    case TokenKind::KwIf:
        return ParseIfExpression();
    default:
        ReportAtCurrent(DiagnosticKind::ExpectedExpression, "expected an expression" + Found());
        return nullptr;
    }
}

ExprPtr Parser::ParseParenthesized() {
    Nesting nesting(*this);
    if (!nesting.Ok()) {
        return nullptr;
    }
    const SourceLoc begin = BeginOfCurrent();
    Advance(); // '('
    ExprPtr first = ParseExpression();
    if (!first) {
        return nullptr;
    }
    if (!At(TokenKind::Comma)) {
        if (!Expect(TokenKind::RParen, "to match this '('")) {
            return nullptr;
        }
        return first;
    }
    auto tuple = std::make_unique<TupleExpr>(SourceRange{});
    uint32_t depth = first->depth;
    tuple->elements.push_back(std::move(first));
    while (Accept(TokenKind::Comma) && !At(TokenKind::RParen)) {
        ExprPtr element = ParseExpression();
        if (!element) {
            return nullptr;
        }
        depth = std::max(depth, element->depth);
        tuple->elements.push_back(std::move(element));
    }
    if (!Expect(TokenKind::RParen, "to end the tuple")) {
        return nullptr;
    }
    tuple->range = From(begin);
    tuple->depth = depth + 1;
    return tuple;
}

ExprPtr Parser::ParseArrayLiteral() {
    Nesting nesting(*this);
    if (!nesting.Ok()) {
        return nullptr;
    }
    const SourceLoc begin = BeginOfCurrent();
    Advance(); // '['
    auto array = std::make_unique<ArrayExpr>(SourceRange{});
    uint32_t depth = 0;
    while (!At(TokenKind::RBracket)) {
        ExprPtr element = ParseExpression();
        if (!element) {
            return nullptr;
        }
        depth = std::max(depth, element->depth);
        array->elements.push_back(std::move(element));
        if (!Accept(TokenKind::Comma)) {
            break;
        }
    }
    if (!Expect(TokenKind::RBracket, "to end the array")) {
        return nullptr;
    }
    array->range = From(begin);
    array->depth = depth + 1;
    return array;
}

ExprPtr Parser::ParseIfExpression() {
    Nesting nesting(*this);
    if (!nesting.Ok()) {
        return nullptr;
    }
    const SourceLoc begin = BeginOfCurrent();
    const Token& keyword = Advance(); // 'if'
    auto e = std::make_unique<IfExpr>(SourceRange{});
    e->condition = ParseExpression();
    if (!e->condition) {
        return nullptr;
    }
    e->thenBlock = ParseBlock("the 'if' expression");
    if (!e->thenBlock) {
        return nullptr;
    }
    if (!Accept(TokenKind::KwElse)) {
        if (!Stopped()) {
            diags_.Report(DiagnosticKind::IfExpressionWithoutElse, keyword.range,
                          "an 'if' used as a value needs an 'else' branch");
        }
        return nullptr;
    }
    if (At(TokenKind::KwIf)) {
        const SourceLoc elseBegin = BeginOfCurrent();
        ExprPtr nested = ParseIfExpression();
        if (!nested) {
            return nullptr;
        }
        e->elseBlock = std::make_unique<Block>();
        e->elseBlock->tail = std::move(nested);
        e->elseBlock->range = From(elseBegin);
    } else {
        e->elseBlock = ParseBlock("the 'else' branch");
        if (!e->elseBlock) {
            return nullptr;
        }
    }
    e->range = From(begin);
    e->depth = e->condition->depth + 1;
    return e;
}

} // namespace aether::frontend
