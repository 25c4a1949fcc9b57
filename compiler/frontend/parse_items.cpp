// Modules and items: imports, attributes, const, struct, fn, strategy, integrator, mutation and
// extern declarations (grammar/aeth.ebnf, "modules").
#include "frontend/parser_impl.h"

namespace aether::frontend {

void Parser::ParseImport(Module& module, bool afterItems) {
    const SourceLoc begin = BeginOfCurrent();
    const Token& keyword = Advance();
    Import import;
    do {
        auto part = ExpectIdentifier("in the module path of 'import'");
        if (!part) {
            SkipToStatementEnd();
            return;
        }
        import.path.push_back(*part);
    } while (Accept(TokenKind::Dot));
    if (Accept(TokenKind::KwAs)) {
        import.alias = ExpectIdentifier("after 'as'");
        if (!import.alias) {
            SkipToStatementEnd();
            return;
        }
    }
    if (!Expect(TokenKind::Semicolon, "after the import")) {
        SkipToStatementEnd();
        return;
    }
    import.range = From(begin);
    if (afterItems) {
        diags_.Report(DiagnosticKind::ImportAfterItem, keyword.range,
                      "imports must come before the first item of a module");
    }
    module.imports.push_back(std::move(import));
}

std::optional<Attribute> Parser::ParseAttribute() {
    const SourceLoc begin = BeginOfCurrent();
    Advance(); // '@'
    auto name = ExpectIdentifier("after '@'");
    if (!name) {
        return std::nullopt;
    }
    Attribute attribute{{}, *name, {}};
    if (At(TokenKind::LParen)) {
        Advance();
        auto arguments = ParseArguments(TokenKind::RParen, "attribute");
        if (!arguments) {
            return std::nullopt;
        }
        attribute.arguments = std::move(*arguments);
    }
    attribute.range = From(begin);
    return attribute;
}

ItemPtr Parser::ParseItem() {
    std::string doc = TakeDocComments();
    std::vector<Attribute> attributes;
    while (At(TokenKind::At)) {
        auto attribute = ParseAttribute();
        if (!attribute) {
            return nullptr;
        }
        attributes.push_back(std::move(*attribute));
    }
    const SourceLoc begin = BeginOfCurrent();
    ItemPtr item;
    switch (Peek().kind) {
    case TokenKind::KwConst:
        item = ParseConst(begin);
        break;
    case TokenKind::KwStruct:
        item = ParseStruct(begin);
        break;
    case TokenKind::KwFn:
        item = ParseFunction(begin);
        break;
    case TokenKind::KwStrategy:
        item = ParseStrategy(begin);
        break;
    case TokenKind::KwIntegrator:
        item = ParseIntegrator(begin);
        break;
    case TokenKind::KwMutation:
        item = ParseMutation(begin);
        break;
    case TokenKind::KwExtern:
        item = ParseExtern(begin);
        break;
    default:
        ReportAtCurrent(DiagnosticKind::ExpectedItem,
                        "expected an item (strategy, integrator, fn, mutation, struct, const, "
                        "extern or import)"
                            + Found());
        return nullptr;
    }
    if (item) {
        item->doc = std::move(doc);
        item->attributes = std::move(attributes);
    }
    return item;
}

std::optional<Parameter> Parser::ParseParameter() {
    const SourceLoc begin = BeginOfCurrent();
    auto name = ExpectIdentifier("for a parameter");
    if (!name || !Expect(TokenKind::Colon, "after the parameter name")) {
        return std::nullopt;
    }
    Parameter p{{}, *name, ParseType(), nullptr};
    if (!p.type) {
        return std::nullopt;
    }
    if (Accept(TokenKind::Assign)) {
        p.defaultValue = ParseExpression();
        if (!p.defaultValue) {
            return std::nullopt;
        }
    }
    p.range = From(begin);
    return p;
}

std::optional<std::vector<Parameter>> Parser::ParseParameters(std::string_view owner) {
    if (!Expect(TokenKind::LParen, "to begin the parameters of " + std::string(owner))) {
        return std::nullopt;
    }
    std::vector<Parameter> parameters;
    while (!At(TokenKind::RParen)) {
        auto p = ParseParameter();
        if (!p) {
            return std::nullopt;
        }
        parameters.push_back(std::move(*p));
        if (!Accept(TokenKind::Comma)) {
            break;
        }
    }
    if (!Expect(TokenKind::RParen, "to end the parameters of " + std::string(owner))) {
        return std::nullopt;
    }
    return parameters;
}

bool Parser::ParseSignature(Signature& signature, std::string_view owner, bool resultRequired) {
    auto parameters = ParseParameters(owner);
    if (!parameters) {
        return false;
    }
    signature.parameters = std::move(*parameters);
    if (resultRequired || At(TokenKind::Arrow)) {
        if (!Expect(TokenKind::Arrow, "and the result type of " + std::string(owner))) {
            return false;
        }
        signature.result = ParseType();
        return signature.result != nullptr;
    }
    return true;
}

std::unique_ptr<ConstItem> Parser::ParseConst(SourceLoc begin) {
    Advance(); // 'const'
    auto item = std::make_unique<ConstItem>(SourceRange{});
    auto name = ExpectIdentifier("after 'const'");
    if (!name) {
        return nullptr;
    }
    item->name = *name;
    if (Accept(TokenKind::Colon)) {
        item->type = ParseType();
        if (!item->type) {
            return nullptr;
        }
    }
    if (!Expect(TokenKind::Assign, "and the value of the constant")) {
        return nullptr;
    }
    item->value = ParseExpression();
    if (!item->value || !Expect(TokenKind::Semicolon, "after the constant")) {
        return nullptr;
    }
    item->range = From(begin);
    return item;
}

std::unique_ptr<StructItem> Parser::ParseStruct(SourceLoc begin) {
    Advance(); // 'struct'
    auto item = std::make_unique<StructItem>(SourceRange{});
    auto name = ExpectIdentifier("after 'struct'");
    if (!name || !Expect(TokenKind::LBrace, "to begin the fields of the struct")) {
        return nullptr;
    }
    item->name = *name;
    while (!At(TokenKind::RBrace)) {
        Field field;
        field.doc = TakeDocComments();
        auto fieldName = ExpectIdentifier("for a field");
        if (!fieldName || !Expect(TokenKind::Colon, "after the field name")) {
            return nullptr;
        }
        field.name = *fieldName;
        field.type = ParseType();
        if (!field.type) {
            return nullptr;
        }
        item->fields.push_back(std::move(field));
        if (!Accept(TokenKind::Comma)) {
            break;
        }
    }
    if (!Expect(TokenKind::RBrace, "to end the fields of the struct")) {
        return nullptr;
    }
    item->range = From(begin);
    return item;
}

// fn, strategy and mutation share their shape: keyword, name, signature, body.
template <typename ItemT>
std::unique_ptr<ItemT> Parser::ParseCallable(SourceLoc begin, std::string_view owner,
                                             bool resultRequired) {
    const std::string keyword(Advance().text);
    auto item = std::make_unique<ItemT>(SourceRange{});
    auto name = ExpectIdentifier("after '" + keyword + "'");
    if (!name) {
        return nullptr;
    }
    item->name = *name;
    if (!ParseSignature(item->signature, owner, resultRequired)) {
        return nullptr;
    }
    item->body = ParseBlock(owner);
    if (!item->body) {
        return nullptr;
    }
    item->range = From(begin);
    return item;
}

std::unique_ptr<FunctionItem> Parser::ParseFunction(SourceLoc begin) {
    return ParseCallable<FunctionItem>(begin, "the function", /*resultRequired=*/false);
}

std::unique_ptr<StrategyItem> Parser::ParseStrategy(SourceLoc begin) {
    auto item = ParseCallable<StrategyItem>(begin, "the strategy", /*resultRequired=*/true);
    if (!item || !Accept(TokenKind::KwInverse)) {
        return item;
    }
    if (!Expect(TokenKind::LParen, "after 'inverse'")) {
        return nullptr;
    }
    item->inverseParameter = ParseParameter();
    if (!item->inverseParameter || !Expect(TokenKind::RParen, "after the inverse's parameter")) {
        return nullptr;
    }
    item->inverseBody = ParseBlock("the inverse");
    if (!item->inverseBody) {
        return nullptr;
    }
    item->range = From(begin);
    return item;
}

std::unique_ptr<MutationItem> Parser::ParseMutation(SourceLoc begin) {
    return ParseCallable<MutationItem>(begin, "the mutation", /*resultRequired=*/true);
}

std::unique_ptr<IntegratorItem> Parser::ParseIntegrator(SourceLoc begin) {
    Advance(); // 'integrator'
    auto item = std::make_unique<IntegratorItem>(SourceRange{});
    auto name = ExpectIdentifier("after 'integrator'");
    if (!name) {
        return nullptr;
    }
    item->name = *name;
    auto parameters = ParseParameters("the integrator");
    if (!parameters || !Expect(TokenKind::LBrace, "to begin the integrator's body")) {
        return nullptr;
    }
    item->parameters = std::move(*parameters);
    while (!At(TokenKind::RBrace) && !At(TokenKind::EndOfFile)) {
        std::string doc = TakeDocComments();
        if (!At(TokenKind::KwFn)) {
            ReportAtCurrent(DiagnosticKind::ExpectedToken,
                            "expected 'fn' in the body of an integrator" + Found());
            return nullptr;
        }
        auto function = ParseFunction(BeginOfCurrent());
        if (!function) {
            return nullptr;
        }
        function->doc = std::move(doc);
        item->functions.push_back(std::move(function));
    }
    if (!Expect(TokenKind::RBrace, "to end the integrator's body")) {
        return nullptr;
    }
    item->range = From(begin);
    return item;
}

std::unique_ptr<ExternItem> Parser::ParseExtern(SourceLoc begin) {
    Advance(); // 'extern'
    const bool strategy = At(TokenKind::KwStrategy);
    if (!strategy && !At(TokenKind::KwFn)) {
        ReportAtCurrent(DiagnosticKind::ExpectedToken,
                        "expected 'fn' or 'strategy' after 'extern'" + Found());
        Advance(); // part of the broken declaration: recovery must not restart an item here
        return nullptr;
    }
    Advance();
    auto item = std::make_unique<ExternItem>(SourceRange{}, strategy);
    auto name = ExpectIdentifier(strategy ? "after 'extern strategy'" : "after 'extern fn'");
    if (!name) {
        return nullptr;
    }
    item->name = *name;
    if (!ParseSignature(item->signature, "the declaration", /*resultRequired=*/true)
        || !Expect(TokenKind::Semicolon, "after an extern declaration")) {
        return nullptr;
    }
    item->range = From(begin);
    return item;
}

} // namespace aether::frontend
