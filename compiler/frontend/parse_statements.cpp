// Blocks and statements (grammar/aeth.ebnf, "statements").
#include "frontend/parser_impl.h"

namespace aether::frontend {

namespace {

std::optional<AssignOp> AssignmentOperator(TokenKind kind) {
    switch (kind) {
    case TokenKind::Assign:
        return AssignOp::Assign;
    case TokenKind::PlusAssign:
        return AssignOp::Add;
    case TokenKind::MinusAssign:
        return AssignOp::Sub;
    case TokenKind::StarAssign:
        return AssignOp::Mul;
    case TokenKind::SlashAssign:
        return AssignOp::Div;
    default:
        return std::nullopt;
    }
}

bool IsAssignable(const Expr& e) {
    return e.kind == ExprKind::Name || e.kind == ExprKind::Member || e.kind == ExprKind::Index;
}

} // namespace

BlockPtr Parser::ParseBlock(std::string_view owner) {
    Nesting nesting(*this);
    if (!nesting.Ok()) {
        return nullptr;
    }
    const SourceLoc begin = BeginOfCurrent();
    if (!Expect(TokenKind::LBrace, "to begin the body of " + std::string(owner))) {
        return nullptr;
    }
    auto block = std::make_unique<Block>();
    while (!At(TokenKind::RBrace) && !At(TokenKind::EndOfFile)) {
        if (Stopped()) {
            return nullptr;
        }
        if (block->tail) {
            // An expression without ';' followed by more code.
            Expect(TokenKind::Semicolon, "after the expression");
            block->tail.reset();
            SkipToStatementEnd();
            continue;
        }
        if (StmtPtr stmt = ParseStatement(&block->tail)) {
            block->statements.push_back(std::move(stmt));
        } else if (!block->tail) {
            if (Stopped()) {
                return nullptr;
            }
            SkipToStatementEnd();
        }
    }
    if (!Expect(TokenKind::RBrace, "to end the body of " + std::string(owner))) {
        return nullptr;
    }
    block->range = From(begin);
    return block;
}

// Parses one statement; an expression directly followed by '}' is instead stored in `tail`
// (the value of the enclosing block), and null is returned.
StmtPtr Parser::ParseStatement(ExprPtr* tail) {
    Nesting nesting(*this);
    if (!nesting.Ok()) {
        return nullptr;
    }
    const SourceLoc begin = BeginOfCurrent();
    switch (Peek().kind) {
    case TokenKind::KwLet:
        return ParseLet();
    case TokenKind::KwVar:
        return ParseVar();
    case TokenKind::KwIf:
        return ParseIf();
    case TokenKind::KwWhile:
        return ParseWhile();
    case TokenKind::KwFor:
        return ParseFor();
    case TokenKind::KwReturn:
        return ParseReturn();
    case TokenKind::KwBreak:
    case TokenKind::KwContinue: {
        const bool isBreak = At(TokenKind::KwBreak);
        Advance();
        if (!Expect(TokenKind::Semicolon, isBreak ? "after 'break'" : "after 'continue'")) {
            return nullptr;
        }
        if (isBreak) {
            return std::make_unique<BreakStmt>(From(begin));
        }
        return std::make_unique<ContinueStmt>(From(begin));
    }
    case TokenKind::LBrace: {
        BlockPtr block = ParseBlock("the block");
        if (!block) {
            return nullptr;
        }
        return std::make_unique<BlockStmt>(From(begin), std::move(block));
    }
    case TokenKind::RParen:
    case TokenKind::RBracket:
        ReportAtCurrent(DiagnosticKind::UnexpectedClosingDelimiter,
                        "unexpected '" + std::string(Peek().text) + "' without a matching opening '"
                            + (At(TokenKind::RParen) ? "(" : "[") + "'");
        Advance();
        return nullptr;
    default:
        break;
    }

    ExprPtr expr = ParseExpression();
    if (!expr) {
        return nullptr;
    }
    if (auto op = AssignmentOperator(Peek().kind)) {
        const Token& opToken = Advance();
        if (!IsAssignable(*expr)) {
            diags_.Report(DiagnosticKind::InvalidAssignmentTarget, expr->range,
                          "the left side of '" + std::string(opToken.text)
                              + "' must be a variable, a member or an element");
            return nullptr;
        }
        auto assign = std::make_unique<AssignStmt>(SourceRange{}, *op);
        assign->target = std::move(expr);
        assign->value = ParseExpression();
        if (!assign->value || !Expect(TokenKind::Semicolon, "after the assignment")) {
            return nullptr;
        }
        assign->range = From(begin);
        return assign;
    }
    if (At(TokenKind::RBrace) && tail) {
        *tail = std::move(expr);
        return nullptr;
    }
    if (!Expect(TokenKind::Semicolon, "after the expression")) {
        return nullptr;
    }
    return std::make_unique<ExprStmt>(From(begin), std::move(expr));
}

std::optional<Binding> Parser::ParseBinding() {
    Nesting nesting(*this);
    if (!nesting.Ok()) {
        return std::nullopt;
    }
    const SourceLoc begin = BeginOfCurrent();
    Binding binding;
    if (Accept(TokenKind::LParen)) {
        do {
            auto element = ParseBinding();
            if (!element) {
                return std::nullopt;
            }
            binding.elements.push_back(std::move(*element));
        } while (Accept(TokenKind::Comma) && !At(TokenKind::RParen));
        if (!Expect(TokenKind::RParen, "to end the tuple of names")) {
            return std::nullopt;
        }
    } else {
        binding.name = ExpectIdentifier("after 'let'");
        if (!binding.name) {
            return std::nullopt;
        }
    }
    binding.range = From(begin);
    return binding;
}

StmtPtr Parser::ParseLet() {
    const SourceLoc begin = BeginOfCurrent();
    Advance(); // 'let'
    auto let = std::make_unique<LetStmt>(SourceRange{});
    auto binding = ParseBinding();
    if (!binding) {
        return nullptr;
    }
    let->binding = std::move(*binding);
    if (Accept(TokenKind::Colon)) {
        let->type = ParseType();
        if (!let->type) {
            return nullptr;
        }
    }
    if (!Expect(TokenKind::Assign, "after the name in the 'let' statement")) {
        return nullptr;
    }
    let->value = ParseExpression();
    if (!let->value || !Expect(TokenKind::Semicolon, "after the 'let' statement")) {
        return nullptr;
    }
    let->range = From(begin);
    return let;
}

StmtPtr Parser::ParseVar() {
    const SourceLoc begin = BeginOfCurrent();
    Advance(); // 'var'
    auto var = std::make_unique<VarStmt>(SourceRange{});
    auto name = ExpectIdentifier("after 'var'");
    if (!name) {
        return nullptr;
    }
    var->name = *name;
    if (Accept(TokenKind::Colon)) {
        var->type = ParseType();
        if (!var->type) {
            return nullptr;
        }
    }
    if (!Expect(TokenKind::Assign, "and the initial value of the variable")) {
        return nullptr;
    }
    var->value = ParseExpression();
    if (!var->value || !Expect(TokenKind::Semicolon, "after the 'var' statement")) {
        return nullptr;
    }
    var->range = From(begin);
    return var;
}

StmtPtr Parser::ParseIf() {
    Nesting nesting(*this);
    if (!nesting.Ok()) {
        return nullptr;
    }
    const SourceLoc begin = BeginOfCurrent();
    Advance(); // 'if'
    auto stmt = std::make_unique<IfStmt>(SourceRange{});
    stmt->condition = ParseExpression();
    if (!stmt->condition) {
        return nullptr;
    }
    stmt->thenBlock = ParseBlock("the 'if'");
    if (!stmt->thenBlock) {
        return nullptr;
    }
    if (Accept(TokenKind::KwElse)) {
        if (At(TokenKind::KwIf)) {
            stmt->elseBranch = ParseIf();
        } else {
            const SourceLoc elseBegin = BeginOfCurrent();
            if (BlockPtr block = ParseBlock("the 'else'")) {
                stmt->elseBranch = std::make_unique<BlockStmt>(From(elseBegin), std::move(block));
            }
        }
        if (!stmt->elseBranch) {
            return nullptr;
        }
    }
    stmt->range = From(begin);
    return stmt;
}

StmtPtr Parser::ParseWhile() {
    const SourceLoc begin = BeginOfCurrent();
    Advance(); // 'while'
    auto stmt = std::make_unique<WhileStmt>(SourceRange{});
    stmt->condition = ParseExpression();
    if (!stmt->condition) {
        return nullptr;
    }
    stmt->body = ParseBlock("the 'while' loop");
    if (!stmt->body) {
        return nullptr;
    }
    stmt->range = From(begin);
    return stmt;
}

StmtPtr Parser::ParseFor() {
    const SourceLoc begin = BeginOfCurrent();
    Advance(); // 'for'
    auto stmt = std::make_unique<ForStmt>(SourceRange{});
    auto variable = ExpectIdentifier("for the loop variable after 'for'");
    if (!variable || !Expect(TokenKind::KwIn, "after the loop variable")) {
        return nullptr;
    }
    stmt->variable = *variable;
    stmt->begin = ParseExpression();
    if (!stmt->begin) {
        return nullptr;
    }
    if (Accept(TokenKind::DotDot)) {
        stmt->end = ParseExpression();
        if (!stmt->end) {
            return nullptr;
        }
    }
    stmt->body = ParseBlock("the 'for' loop");
    if (!stmt->body) {
        return nullptr;
    }
    stmt->range = From(begin);
    return stmt;
}

StmtPtr Parser::ParseReturn() {
    const SourceLoc begin = BeginOfCurrent();
    Advance(); // 'return'
    ExprPtr value;
    if (!At(TokenKind::Semicolon)) {
        value = ParseExpression();
        if (!value) {
            return nullptr;
        }
    }
    if (!Expect(TokenKind::Semicolon, "after the 'return' statement")) {
        return nullptr;
    }
    return std::make_unique<ReturnStmt>(From(begin), std::move(value));
}

} // namespace aether::frontend
