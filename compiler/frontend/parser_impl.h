// The parser's internal state, shared by its translation units (parse_*.cpp, one per part of
// the grammar). Not part of the frontend's interface: include parser.h instead.
#pragma once

#include "frontend/parser.h"

#include <optional>
#include <string>
#include <string_view>

namespace aether::frontend {

class Parser {
public:
    Parser(const SourceFile& file, const std::vector<Token>& tokens, DiagnosticEngine& diags,
           ParserLimits limits);
    Module ParseModule();

private:
    // ---- tokens (parser.cpp)
    const Token& Peek(size_t ahead = 0) const;
    bool At(TokenKind kind) const { return Peek().kind == kind; }
    const Token& Advance();
    bool Accept(TokenKind kind);
    // Consumes a `kind` token, or reports "expected <kind> <context>" and returns nullopt.
    std::optional<Token> Expect(TokenKind kind, std::string_view context);
    std::optional<Identifier> ExpectIdentifier(std::string_view context);
    // The (empty) range just after the last consumed token: where a missing ';' belongs.
    SourceRange AfterPrevious() const;
    SourceLoc BeginOfCurrent() const { return Peek().range.begin; }
    SourceRange From(SourceLoc begin) const;
    std::string Found() const; // ", found 'x'" for diagnostics
    // Diagnostics at the current token. None is reported at an Invalid token: the lexer has
    // already said what is wrong there, and a second message would only repeat it.
    void ReportAtCurrent(DiagnosticKind kind, std::string message);
    std::string TakeDocComments();
    void WarnAboutUnattachedDocComments();

    // ---- recovery (parser.cpp)
    bool Stopped() const { return bailing_ || diags_.LimitReached(); }
    void SkipToNextItem();
    void SkipToStatementEnd();
    // Nesting guard: false (after one diagnostic, and bailing out) when too deep.
    class Nesting {
    public:
        explicit Nesting(Parser& p);
        ~Nesting() { --parser_.nesting_; }
        Nesting(const Nesting&) = delete;
        Nesting& operator=(const Nesting&) = delete;
        bool Ok() const { return ok_; }

    private:
        Parser& parser_;
        bool ok_;
    };
    void ReportTooDeep(SourceRange range, std::string_view what, uint32_t limit);
    // Computes a new node's depth from its children; false if it exceeds the limit.
    bool CheckDepth(Expr& e, std::initializer_list<const Expr*> children);

    // ---- items (parse_items.cpp)
    void ParseImport(Module& module, bool afterItems);
    ItemPtr ParseItem();
    std::optional<Attribute> ParseAttribute();
    std::unique_ptr<ConstItem> ParseConst(SourceLoc begin);
    std::unique_ptr<StructItem> ParseStruct(SourceLoc begin);
    template <typename ItemT>
    std::unique_ptr<ItemT> ParseCallable(SourceLoc begin, std::string_view owner,
                                         bool resultRequired);
    std::unique_ptr<FunctionItem> ParseFunction(SourceLoc begin);
    std::unique_ptr<StrategyItem> ParseStrategy(SourceLoc begin);
    std::unique_ptr<IntegratorItem> ParseIntegrator(SourceLoc begin);
    std::unique_ptr<MutationItem> ParseMutation(SourceLoc begin);
    std::unique_ptr<ExternItem> ParseExtern(SourceLoc begin);
    std::optional<std::vector<Parameter>> ParseParameters(std::string_view owner);
    std::optional<Parameter> ParseParameter();
    bool ParseSignature(Signature& signature, std::string_view owner, bool resultRequired);

    // ---- types (parse_types.cpp)
    TypePtr ParseType();

    // ---- statements (parse_statements.cpp)
    BlockPtr ParseBlock(std::string_view owner);
    StmtPtr ParseStatement(ExprPtr* tail);
    StmtPtr ParseLet();
    StmtPtr ParseVar();
    StmtPtr ParseIf();
    StmtPtr ParseWhile();
    StmtPtr ParseFor();
    StmtPtr ParseReturn();
    std::optional<Binding> ParseBinding();

    // ---- expressions (parse_expressions.cpp)
    ExprPtr ParseExpression();
    ExprPtr ParseBinary(int minPrecedence);
    ExprPtr ParseUnary();
    ExprPtr ParsePostfix(ExprPtr base);
    ExprPtr ParsePrimary();
    ExprPtr ParseIfExpression();
    ExprPtr ParseParenthesized();
    ExprPtr ParseArrayLiteral();
    bool AtGenericArguments() const;
    std::optional<std::vector<Argument>> ParseArguments(TokenKind close, std::string_view owner);

    const SourceFile& file_;
    const std::vector<Token>& tokens_;
    DiagnosticEngine& diags_;
    ParserLimits limits_;
    std::vector<size_t> significant_; // indices of the tokens that are not doc comments
    std::vector<bool> docUsed_;       // per token: a doc comment attached to a declaration
    size_t pos_ = 0;                  // index into significant_
    uint32_t nesting_ = 0;
    bool bailing_ = false;
};

} // namespace aether::frontend
