// The syntax tree of one Aether module, as written (grammar/aeth.ebnf). Every node carries
// the source range it was parsed from. Nodes own their children; the parser builds the tree
// once and nothing modifies it afterwards (semantic analysis records its results elsewhere).
//
// Each node kind of ast_nodes.def is one struct here, tagged with its kind; `As<T>()` is the
// checked downcast and ast_visitor.h dispatches on the kind.
#pragma once

#include "frontend/source_manager.h"

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace aether::frontend {

enum class TypeKind : uint8_t {
#define AETHER_TYPE_NODE(name) name,
#include "frontend/ast_nodes.def"
};
enum class ExprKind : uint8_t {
#define AETHER_EXPR_NODE(name) name,
#include "frontend/ast_nodes.def"
};
enum class StmtKind : uint8_t {
#define AETHER_STMT_NODE(name) name,
#include "frontend/ast_nodes.def"
};
enum class ItemKind : uint8_t {
#define AETHER_ITEM_NODE(name) name,
#include "frontend/ast_nodes.def"
};

const char* Name(TypeKind kind);
const char* Name(ExprKind kind);
const char* Name(StmtKind kind);
const char* Name(ItemKind kind);

// The common part of the four node families: a kind tag and a source range.
template <typename KindT>
struct Node {
    using Kind = KindT;
    const KindT kind;
    SourceRange range;

    Node(KindT k, SourceRange r) : kind(k), range(r) {}
    Node(const Node&) = delete;
    Node& operator=(const Node&) = delete;
    virtual ~Node() = default;

    template <typename T>
    const T* As() const {
        return kind == T::kKind ? static_cast<const T*>(this) : nullptr;
    }
};

struct TypeRef;
struct Expr;
struct Stmt;
struct Item;
using TypePtr = std::unique_ptr<TypeRef>;
using ExprPtr = std::unique_ptr<Expr>;
using StmtPtr = std::unique_ptr<Stmt>;
using ItemPtr = std::unique_ptr<Item>;

struct Identifier {
    std::string name;
    SourceRange range;
};

// ------------------------------------------------------------------------------- types

struct TypeRef : Node<TypeKind> {
    using Node::Node;
};

struct NamedType : TypeRef {
    static constexpr TypeKind kKind = TypeKind::Named;
    NamedType(SourceRange r, Identifier n) : TypeRef(kKind, r), name(std::move(n)) {}
    Identifier name;
};

struct ArrayType : TypeRef {
    static constexpr TypeKind kKind = TypeKind::Array;
    ArrayType(SourceRange r) : TypeRef(kKind, r) {}
    TypePtr element;
    std::optional<uint64_t> size; // [T; N]; unsized: [T]
};

struct TupleType : TypeRef {
    static constexpr TypeKind kKind = TypeKind::Tuple;
    TupleType(SourceRange r) : TypeRef(kKind, r) {}
    std::vector<TypePtr> elements;
};

struct CallableType : TypeRef {
    static constexpr TypeKind kKind = TypeKind::Callable;
    CallableType(SourceRange r, bool strategy) : TypeRef(kKind, r), isStrategy(strategy) {}
    bool isStrategy; // strategy(...) -> T, else fn(...) -> T
    std::vector<TypePtr> parameters;
    TypePtr result;
};

// ------------------------------------------------------------------------------- expressions

struct Expr : Node<ExprKind> {
    using Node::Node;
    // Height of the tree below this node (a leaf is 1). The parser bounds it, so that no later
    // recursive pass over an expression can overflow the stack.
    uint32_t depth = 1;
};

struct Block;
using BlockPtr = std::unique_ptr<Block>;

struct IntLiteralExpr : Expr {
    static constexpr ExprKind kKind = ExprKind::IntLiteral;
    IntLiteralExpr(SourceRange r, int64_t v) : Expr(kKind, r), value(v) {}
    int64_t value;
};

struct FloatLiteralExpr : Expr {
    static constexpr ExprKind kKind = ExprKind::FloatLiteral;
    FloatLiteralExpr(SourceRange r, std::string s) : Expr(kKind, r), spelling(std::move(s)) {}
    // Kept as written: the symbolic engine reads decimals exactly (0.05 is 1/20).
    std::string spelling;
};

struct StringLiteralExpr : Expr {
    static constexpr ExprKind kKind = ExprKind::StringLiteral;
    StringLiteralExpr(SourceRange r, std::string v) : Expr(kKind, r), value(std::move(v)) {}
    std::string value; // escapes resolved
};

struct BoolLiteralExpr : Expr {
    static constexpr ExprKind kKind = ExprKind::BoolLiteral;
    BoolLiteralExpr(SourceRange r, bool v) : Expr(kKind, r), value(v) {}
    bool value;
};

struct NameExpr : Expr {
    static constexpr ExprKind kKind = ExprKind::Name;
    NameExpr(SourceRange r, std::string n) : Expr(kKind, r), name(std::move(n)) {}
    std::string name;
};

enum class UnaryOp : uint8_t { Negate, Not };
const char* Spelling(UnaryOp op);

struct UnaryExpr : Expr {
    static constexpr ExprKind kKind = ExprKind::Unary;
    UnaryExpr(SourceRange r, UnaryOp o, ExprPtr e) : Expr(kKind, r), op(o), operand(std::move(e)) {}
    UnaryOp op;
    ExprPtr operand;
};

enum class BinaryOp : uint8_t { Add, Sub, Mul, Div, Rem, Eq, Ne, Lt, Le, Gt, Ge, And, Or };
const char* Spelling(BinaryOp op);

struct BinaryExpr : Expr {
    static constexpr ExprKind kKind = ExprKind::Binary;
    BinaryExpr(SourceRange r, BinaryOp o, ExprPtr a, ExprPtr b)
        : Expr(kKind, r), op(o), lhs(std::move(a)), rhs(std::move(b)) {}
    BinaryOp op;
    ExprPtr lhs, rhs;
};

// `constant f(x)`: an external call whose result is locally constant (see docs/language.md).
struct ConstantExpr : Expr {
    static constexpr ExprKind kKind = ExprKind::Constant;
    ConstantExpr(SourceRange r, ExprPtr e) : Expr(kKind, r), operand(std::move(e)) {}
    ExprPtr operand;
};

struct Argument {
    std::optional<Identifier> name; // `name = value`
    ExprPtr value;
};

struct CallExpr : Expr {
    static constexpr ExprKind kKind = ExprKind::Call;
    CallExpr(SourceRange r, ExprPtr c) : Expr(kKind, r), callee(std::move(c)) {}
    ExprPtr callee;
    std::vector<Identifier> genericArgs; // combine<power>(...)
    std::vector<Argument> arguments;
};

struct MemberExpr : Expr {
    static constexpr ExprKind kKind = ExprKind::Member;
    MemberExpr(SourceRange r, ExprPtr b, Identifier m)
        : Expr(kKind, r), base(std::move(b)), member(std::move(m)) {}
    ExprPtr base;
    Identifier member;
};

struct IndexExpr : Expr {
    static constexpr ExprKind kKind = ExprKind::Index;
    IndexExpr(SourceRange r, ExprPtr b, ExprPtr i)
        : Expr(kKind, r), base(std::move(b)), index(std::move(i)) {}
    ExprPtr base, index;
};

struct TupleExpr : Expr {
    static constexpr ExprKind kKind = ExprKind::Tuple;
    TupleExpr(SourceRange r) : Expr(kKind, r) {}
    std::vector<ExprPtr> elements;
};

struct ArrayExpr : Expr {
    static constexpr ExprKind kKind = ExprKind::Array;
    ArrayExpr(SourceRange r) : Expr(kKind, r) {}
    std::vector<ExprPtr> elements;
};

struct IfExpr : Expr {
    static constexpr ExprKind kKind = ExprKind::If;
    IfExpr(SourceRange r) : Expr(kKind, r) {}
    ExprPtr condition;
    BlockPtr thenBlock;
    // `else { ... }`, or for `else if ...` a block holding only that if-expression as its tail.
    BlockPtr elseBlock;
};

// ------------------------------------------------------------------------------- statements

struct Block {
    SourceRange range;
    std::vector<StmtPtr> statements;
    ExprPtr tail; // the block's value: a last expression without ';'
};

struct Stmt : Node<StmtKind> {
    using Node::Node;
};

// `x`, or a (possibly nested) tuple of names: `(a, (b, c))`.
struct Binding {
    SourceRange range;
    std::optional<Identifier> name;
    std::vector<Binding> elements;
};

struct LetStmt : Stmt {
    static constexpr StmtKind kKind = StmtKind::Let;
    LetStmt(SourceRange r) : Stmt(kKind, r) {}
    Binding binding;
    TypePtr type; // null when inferred
    ExprPtr value;
};

struct VarStmt : Stmt {
    static constexpr StmtKind kKind = StmtKind::Var;
    VarStmt(SourceRange r) : Stmt(kKind, r) {}
    Identifier name;
    TypePtr type; // null when inferred
    ExprPtr value;
};

enum class AssignOp : uint8_t { Assign, Add, Sub, Mul, Div };
const char* Spelling(AssignOp op);

struct AssignStmt : Stmt {
    static constexpr StmtKind kKind = StmtKind::Assign;
    AssignStmt(SourceRange r, AssignOp o) : Stmt(kKind, r), op(o) {}
    AssignOp op;
    ExprPtr target, value;
};

struct IfStmt : Stmt {
    static constexpr StmtKind kKind = StmtKind::If;
    IfStmt(SourceRange r) : Stmt(kKind, r) {}
    ExprPtr condition;
    BlockPtr thenBlock;
    StmtPtr elseBranch; // an IfStmt or a BlockStmt, or null
};

struct WhileStmt : Stmt {
    static constexpr StmtKind kKind = StmtKind::While;
    WhileStmt(SourceRange r) : Stmt(kKind, r) {}
    ExprPtr condition;
    BlockPtr body;
};

// `for i in begin .. end { }` over integers, or `for c in sequence { }`.
struct ForStmt : Stmt {
    static constexpr StmtKind kKind = StmtKind::For;
    ForStmt(SourceRange r) : Stmt(kKind, r) {}
    Identifier variable;
    ExprPtr begin;
    ExprPtr end; // null when iterating over a sequence
    BlockPtr body;
};

struct ReturnStmt : Stmt {
    static constexpr StmtKind kKind = StmtKind::Return;
    ReturnStmt(SourceRange r, ExprPtr v) : Stmt(kKind, r), value(std::move(v)) {}
    ExprPtr value; // null for `return;`
};

struct BreakStmt : Stmt {
    static constexpr StmtKind kKind = StmtKind::Break;
    BreakStmt(SourceRange r) : Stmt(kKind, r) {}
};

struct ContinueStmt : Stmt {
    static constexpr StmtKind kKind = StmtKind::Continue;
    ContinueStmt(SourceRange r) : Stmt(kKind, r) {}
};

struct ExprStmt : Stmt {
    static constexpr StmtKind kKind = StmtKind::Expr;
    ExprStmt(SourceRange r, ExprPtr e) : Stmt(kKind, r), expr(std::move(e)) {}
    ExprPtr expr;
};

struct BlockStmt : Stmt {
    static constexpr StmtKind kKind = StmtKind::Block;
    BlockStmt(SourceRange r, BlockPtr b) : Stmt(kKind, r), block(std::move(b)) {}
    BlockPtr block;
};

// ------------------------------------------------------------------------------- items

struct Attribute {
    SourceRange range;
    Identifier name;
    std::vector<Argument> arguments;
};

struct Parameter {
    SourceRange range;
    Identifier name;
    TypePtr type;
    ExprPtr defaultValue; // null when required
};

struct Item : Node<ItemKind> {
    using Node::Node;
    std::string doc; // the item's doc comments, one line each, without "///"
    std::vector<Attribute> attributes;
    Identifier name;
};

struct ConstItem : Item {
    static constexpr ItemKind kKind = ItemKind::Const;
    ConstItem(SourceRange r) : Item(kKind, r) {}
    TypePtr type; // null when inferred
    ExprPtr value;
};

struct Field {
    std::string doc;
    Identifier name;
    TypePtr type;
};

struct StructItem : Item {
    static constexpr ItemKind kKind = ItemKind::Struct;
    StructItem(SourceRange r) : Item(kKind, r) {}
    std::vector<Field> fields;
};

// The shared shape of everything callable: parameters, a result type and a body.
struct Signature {
    std::vector<Parameter> parameters;
    TypePtr result; // null for a function without `-> T`
};

struct FunctionItem : Item {
    static constexpr ItemKind kKind = ItemKind::Function;
    FunctionItem(SourceRange r) : Item(kKind, r) {}
    Signature signature;
    BlockPtr body;
};

struct StrategyItem : Item {
    static constexpr ItemKind kKind = ItemKind::Strategy;
    StrategyItem(SourceRange r) : Item(kKind, r) {}
    Signature signature;
    BlockPtr body;
    // A user-supplied inverse, `inverse (x: T) { ... }`: maps a value back to its uniforms.
    std::optional<Parameter> inverseParameter;
    BlockPtr inverseBody;
};

struct IntegratorItem : Item {
    static constexpr ItemKind kKind = ItemKind::Integrator;
    IntegratorItem(SourceRange r) : Item(kKind, r) {}
    std::vector<Parameter> parameters;
    std::vector<std::unique_ptr<FunctionItem>> functions; // pixel(...) and helpers
};

struct MutationItem : Item {
    static constexpr ItemKind kKind = ItemKind::Mutation;
    MutationItem(SourceRange r) : Item(kKind, r) {}
    Signature signature;
    BlockPtr body;
};

struct ExternItem : Item {
    static constexpr ItemKind kKind = ItemKind::Extern;
    ExternItem(SourceRange r, bool strategy) : Item(kKind, r), isStrategy(strategy) {}
    bool isStrategy; // `extern strategy`, else `extern fn`
    Signature signature;
};

struct Import {
    SourceRange range;
    std::vector<Identifier> path; // stdlib.sampling.disk
    std::optional<Identifier> alias;
};

struct Module {
    FileId file = 0;
    std::vector<Import> imports;
    std::vector<ItemPtr> items;
};

} // namespace aether::frontend
