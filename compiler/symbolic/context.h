// The owner and uniquer of expression nodes, as LLVMContext is for LLVM constants. A Context is
// not thread-safe; use one per thread. Nodes live as long as their Context.
#pragma once

#include "symbolic/expr.h"

#include <cstdint>
#include <deque>
#include <optional>
#include <unordered_map>

namespace aether::symbolic {

// An opaque value by which a caller (the frontend) identifies where an expression came from;
// the symbolic engine only stores it and hands it back in error values.
using SourceTag = std::uint64_t;

class Context {
public:
    Context() = default;
    Context(const Context&) = delete;
    Context& operator=(const Context&) = delete;

    Expr Literal(const Rational& value);
    Expr Literal(std::int64_t num, std::int64_t den) { return Literal(Rational(num, den)); }
    Expr Bool(bool value);
    Expr Pi();
    Expr Uniform(int index);
    // A locally constant input. `orthonormal` declares a matrix to be an orthonormal frame
    // (its columns are unit and pairwise orthogonal), or a vector to be a unit direction; the
    // simplifier may then use it.
    Expr Parameter(const std::string& name, Shape shape = Shape::Scalar(),
                   bool orthonormal = false);
    // A pattern variable; its shape only serves to build patterns, it matches any shape.
    Expr Wild(int index, WildKind kind = WildKind::Any, Shape shape = Shape::Scalar());

    // The unique node with these contents. Builders in ops.h check shapes and canonicalise
    // operand order before calling this; it checks nothing.
    Expr Make(NodeKind kind, Shape shape, std::vector<Expr> operands, Payload payload = {});

    // Source tags are side data: they do not take part in node identity, so the first tag
    // given to a node is the one kept.
    void SetSourceTag(Expr e, SourceTag tag) { tags_.try_emplace(e.get(), tag); }
    std::optional<SourceTag> SourceTagOf(Expr e) const;

    std::size_t NodeCount() const { return nodes_.size(); }

    // Simplify's fixed points by node. A node's simplified form depends on the node alone, so
    // it is kept for the Context's lifetime: the density pipeline simplifies the same shared
    // subexpressions (partials, minors, guards) many times over.
    std::unordered_map<const Node*, Expr>& SimplifiedForms() { return simplified_; }
    // SimplifyFully's choices by node, for the same reason (Together is the costlier half).
    std::unordered_map<const Node*, Expr>& FullySimplifiedForms() { return fullySimplified_; }

private:
    std::deque<Node> nodes_;
    std::unordered_multimap<std::uint64_t, const Node*> byHash_;
    std::unordered_map<const Node*, SourceTag> tags_;
    std::unordered_map<const Node*, Expr> simplified_;
    std::unordered_map<const Node*, Expr> fullySimplified_;
};

} // namespace aether::symbolic
