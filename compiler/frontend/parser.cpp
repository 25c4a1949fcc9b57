#include "frontend/parser.h"

#include "frontend/parser_impl.h"

#include <algorithm>

namespace aether::frontend {

namespace {

// Tokens at which an item may start: where recovery from a broken item resumes.
bool StartsItem(TokenKind kind) {
    switch (kind) {
    case TokenKind::KwImport:
    case TokenKind::KwConst:
    case TokenKind::KwStruct:
    case TokenKind::KwFn:
    case TokenKind::KwStrategy:
    case TokenKind::KwIntegrator:
    case TokenKind::KwMutation:
    case TokenKind::KwExtern:
    case TokenKind::At:
        return true;
    default:
        return false;
    }
}

bool StartsStatement(TokenKind kind) {
    switch (kind) {
    case TokenKind::KwLet:
    case TokenKind::KwVar:
    case TokenKind::KwIf:
    case TokenKind::KwWhile:
    case TokenKind::KwFor:
    case TokenKind::KwReturn:
    case TokenKind::KwBreak:
    case TokenKind::KwContinue:
        return true;
    default:
        return false;
    }
}

bool IsCloser(TokenKind kind) {
    return kind == TokenKind::Semicolon || kind == TokenKind::RParen || kind == TokenKind::RBracket
           || kind == TokenKind::RBrace || kind == TokenKind::Comma || kind == TokenKind::Greater;
}

} // namespace

Parser::Parser(const SourceFile& file, const std::vector<Token>& tokens, DiagnosticEngine& diags,
               ParserLimits limits)
    : file_(file), tokens_(tokens), diags_(diags), limits_(limits), docUsed_(tokens.size()) {
    significant_.reserve(tokens.size());
    for (size_t i = 0; i < tokens.size(); ++i) {
        if (!tokens[i].Is(TokenKind::DocComment)) {
            significant_.push_back(i);
        }
    }
}

const Token& Parser::Peek(size_t ahead) const {
    // The last significant token is EndOfFile; peeking past it stays there.
    const size_t i = std::min(pos_ + ahead, significant_.size() - 1);
    return tokens_[significant_[i]];
}

const Token& Parser::Advance() {
    const Token& t = Peek();
    if (pos_ + 1 < significant_.size()) {
        ++pos_;
    }
    return t;
}

bool Parser::Accept(TokenKind kind) {
    if (At(kind)) {
        Advance();
        return true;
    }
    return false;
}

std::string Parser::Found() const {
    const Token& t = Peek();
    if (t.Is(TokenKind::EndOfFile)) {
        return ", found end of file";
    }
    constexpr size_t kMaxShown = 24;
    std::string shown(t.text.substr(0, kMaxShown));
    return ", found '" + shown + (t.text.size() > kMaxShown ? "...'" : "'");
}

SourceRange Parser::AfterPrevious() const {
    if (pos_ == 0) {
        return SourceRange::Point(BeginOfCurrent());
    }
    const Token& prev = tokens_[significant_[pos_ - 1]];
    return SourceRange::Point(SourceLoc{file_.Id(), prev.range.end});
}

SourceRange Parser::From(SourceLoc begin) const {
    if (pos_ == 0) {
        return SourceRange::Point(begin);
    }
    return {begin, tokens_[significant_[pos_ - 1]].range.end};
}

void Parser::ReportAtCurrent(DiagnosticKind kind, std::string message) {
    if (!Stopped() && !At(TokenKind::Invalid)) {
        diags_.Report(kind, Peek().range, std::move(message));
    }
}

std::optional<Token> Parser::Expect(TokenKind kind, std::string_view context) {
    if (At(kind)) {
        return Advance();
    }
    if (!Stopped() && !At(TokenKind::Invalid)) {
        // A missing terminator is reported where it belongs, right after the previous token;
        // anything else at the unexpected token.
        const SourceRange where = IsCloser(kind) ? AfterPrevious() : Peek().range;
        diags_.Report(DiagnosticKind::ExpectedToken, where,
                      "expected " + std::string(Describe(kind)) + " " + std::string(context)
                          + Found());
    }
    return std::nullopt;
}

std::optional<Identifier> Parser::ExpectIdentifier(std::string_view context) {
    if (At(TokenKind::Identifier)) {
        const Token& t = Advance();
        return Identifier{std::string(t.text), t.range};
    }
    if (!Stopped() && !At(TokenKind::Invalid)) {
        const bool keyword = Peek().kind >= TokenKind::KwAs;
        diags_.Report(DiagnosticKind::ExpectedIdentifier, Peek().range,
                      "expected a name " + std::string(context) + Found()
                          + (keyword ? " (a keyword cannot be used as a name)" : ""));
    }
    return std::nullopt;
}

std::string Parser::TakeDocComments() {
    // Doc comments sit between the previous significant token and the current one.
    const size_t end = significant_[pos_];
    size_t begin = pos_ == 0 ? 0 : significant_[pos_ - 1] + 1;
    std::string doc;
    for (size_t i = begin; i < end; ++i) {
        docUsed_[i] = true;
        std::string_view line = tokens_[i].text.substr(3);
        if (!line.empty() && line.front() == ' ') {
            line.remove_prefix(1);
        }
        doc.append(line).push_back('\n');
    }
    return doc;
}

void Parser::WarnAboutUnattachedDocComments() {
    for (size_t i = 0; i < tokens_.size() && !diags_.LimitReached(); ++i) {
        if (tokens_[i].Is(TokenKind::DocComment) && !docUsed_[i]) {
            diags_.Report(DiagnosticKind::MisplacedDocComment, tokens_[i].range,
                          "doc comment is not attached to a declaration; use '//' for an "
                          "ordinary comment");
        }
    }
}

void Parser::SkipToNextItem() {
    int depth = 0;
    while (!At(TokenKind::EndOfFile)) {
        const TokenKind k = Peek().kind;
        if (depth <= 0 && StartsItem(k)) {
            break;
        }
        if (k == TokenKind::LBrace) {
            ++depth;
        } else if (k == TokenKind::RBrace) {
            depth = std::max(0, depth - 1);
        }
        Advance();
    }
    bailing_ = false;
}

void Parser::SkipToStatementEnd() {
    int depth = 0;
    while (!At(TokenKind::EndOfFile)) {
        const TokenKind k = Peek().kind;
        if (depth == 0 && (k == TokenKind::RBrace || StartsStatement(k) || StartsItem(k))) {
            return;
        }
        Advance();
        if (k == TokenKind::LBrace || k == TokenKind::LParen || k == TokenKind::LBracket) {
            ++depth;
        } else if (k == TokenKind::RBrace || k == TokenKind::RParen || k == TokenKind::RBracket) {
            depth = std::max(0, depth - 1);
        } else if (k == TokenKind::Semicolon && depth == 0) {
            return;
        }
    }
}

Parser::Nesting::Nesting(Parser& p) : parser_(p), ok_(true) {
    if (++parser_.nesting_ > parser_.limits_.maxNesting) {
        ok_ = false;
        parser_.ReportTooDeep(parser_.Peek().range, "constructs are", parser_.limits_.maxNesting);
    }
}

void Parser::ReportTooDeep(SourceRange range, std::string_view what, uint32_t limit) {
    if (!Stopped()) {
        diags_.Report(DiagnosticKind::NestingTooDeep, range,
                      "nested " + std::string(what) + " too deep (the limit is "
                          + std::to_string(limit) + ")");
    }
    // Unwind without further diagnostics; recovery resumes at the next item.
    bailing_ = true;
}

bool Parser::CheckDepth(Expr& e, std::initializer_list<const Expr*> children) {
    uint32_t depth = 0;
    for (const Expr* child : children) {
        if (child) {
            depth = std::max(depth, child->depth);
        }
    }
    e.depth = depth + 1;
    if (e.depth > limits_.maxExpressionDepth) {
        ReportTooDeep(e.range, "expressions are", limits_.maxExpressionDepth);
        return false;
    }
    return true;
}

Module Parser::ParseModule() {
    Module module;
    module.file = file_.Id();
    while (!At(TokenKind::EndOfFile) && !diags_.LimitReached()) {
        if (At(TokenKind::KwImport)) {
            ParseImport(module, !module.items.empty());
            continue;
        }
        const size_t before = pos_;
        if (ItemPtr item = ParseItem()) {
            module.items.push_back(std::move(item));
            continue;
        }
        SkipToNextItem();
        if (pos_ == before) {
            Advance(); // an item keyword that could not start an item: never stall on it
        }
    }
    WarnAboutUnattachedDocComments();
    return module;
}

Module Parse(const SourceFile& file, const std::vector<Token>& tokens, DiagnosticEngine& diags,
             ParserLimits limits) {
    return Parser(file, tokens, diags, limits).ParseModule();
}

} // namespace aether::frontend
