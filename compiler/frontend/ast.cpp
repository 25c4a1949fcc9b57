#include "frontend/ast.h"

namespace aether::frontend {

const char* Name(TypeKind kind) {
    switch (kind) {
#define AETHER_TYPE_NODE(name)                                                                     \
    case TypeKind::name:                                                                           \
        return #name "Type";
#include "frontend/ast_nodes.def"
    }
    return "?";
}

const char* Name(ExprKind kind) {
    switch (kind) {
#define AETHER_EXPR_NODE(name)                                                                     \
    case ExprKind::name:                                                                           \
        return #name "Expr";
#include "frontend/ast_nodes.def"
    }
    return "?";
}

const char* Name(StmtKind kind) {
    switch (kind) {
#define AETHER_STMT_NODE(name)                                                                     \
    case StmtKind::name:                                                                           \
        return #name "Stmt";
#include "frontend/ast_nodes.def"
    }
    return "?";
}

const char* Name(ItemKind kind) {
    switch (kind) {
#define AETHER_ITEM_NODE(name)                                                                     \
    case ItemKind::name:                                                                           \
        return #name "Item";
#include "frontend/ast_nodes.def"
    }
    return "?";
}

const char* Spelling(UnaryOp op) {
    return op == UnaryOp::Negate ? "-" : "!";
}

const char* Spelling(BinaryOp op) {
    switch (op) {
    case BinaryOp::Add:
        return "+";
    case BinaryOp::Sub:
        return "-";
    case BinaryOp::Mul:
        return "*";
    case BinaryOp::Div:
        return "/";
    case BinaryOp::Rem:
        return "%";
    case BinaryOp::Eq:
        return "==";
    case BinaryOp::Ne:
        return "!=";
    case BinaryOp::Lt:
        return "<";
    case BinaryOp::Le:
        return "<=";
    case BinaryOp::Gt:
        return ">";
    case BinaryOp::Ge:
        return ">=";
    case BinaryOp::And:
        return "&&";
    case BinaryOp::Or:
        return "||";
    }
    return "?";
}

const char* Spelling(AssignOp op) {
    switch (op) {
    case AssignOp::Assign:
        return "=";
    case AssignOp::Add:
        return "+=";
    case AssignOp::Sub:
        return "-=";
    case AssignOp::Mul:
        return "*=";
    case AssignOp::Div:
        return "/=";
    }
    return "?";
}

} // namespace aether::frontend
