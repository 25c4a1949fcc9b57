// Dispatch on the kind of a syntax-tree node: a visitor derives from ExprVisitor<Self, R> (or
// StmtVisitor, ItemVisitor, TypeVisitor) and defines Visit<Kind>(const <Kind>Expr&) for every
// kind of ast_nodes.def; Visit(node) calls the one for the node's kind. A missing overload is
// a compile error, so adding a node kind finds every visitor that must handle it.
#pragma once

#include "frontend/ast.h"

namespace aether::frontend {

template <typename Derived, typename R = void>
class TypeVisitor {
public:
    R Visit(const TypeRef& t) {
        switch (t.kind) {
#define AETHER_TYPE_NODE(name)                                                                     \
    case TypeKind::name:                                                                           \
        return Self().Visit##name(static_cast<const name##Type&>(t));
#include "frontend/ast_nodes.def"
        }
        return R();
    }

private:
    Derived& Self() { return static_cast<Derived&>(*this); }
};

template <typename Derived, typename R = void>
class ExprVisitor {
public:
    R Visit(const Expr& e) {
        switch (e.kind) {
#define AETHER_EXPR_NODE(name)                                                                     \
    case ExprKind::name:                                                                           \
        return Self().Visit##name(static_cast<const name##Expr&>(e));
#include "frontend/ast_nodes.def"
        }
        return R();
    }

private:
    Derived& Self() { return static_cast<Derived&>(*this); }
};

template <typename Derived, typename R = void>
class StmtVisitor {
public:
    R Visit(const Stmt& s) {
        switch (s.kind) {
#define AETHER_STMT_NODE(name)                                                                     \
    case StmtKind::name:                                                                           \
        return Self().Visit##name(static_cast<const name##Stmt&>(s));
#include "frontend/ast_nodes.def"
        }
        return R();
    }

private:
    Derived& Self() { return static_cast<Derived&>(*this); }
};

template <typename Derived, typename R = void>
class ItemVisitor {
public:
    R Visit(const Item& i) {
        switch (i.kind) {
#define AETHER_ITEM_NODE(name)                                                                     \
    case ItemKind::name:                                                                           \
        return Self().Visit##name(static_cast<const name##Item&>(i));
#include "frontend/ast_nodes.def"
        }
        return R();
    }

private:
    Derived& Self() { return static_cast<Derived&>(*this); }
};

} // namespace aether::frontend
