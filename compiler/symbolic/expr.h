// The expression DAG. Nodes are immutable and hash-consed by their Context: two structurally
// equal expressions are the same node, so equality, hashing and common-subexpression detection
// are pointer operations. Expr is a non-owning handle; the Context owns every node it made.
#pragma once

#include "symbolic/rational.h"
#include "symbolic/shape.h"

#include <cstdint>
#include <functional>
#include <span>
#include <string>
#include <vector>

namespace aether::symbolic {

enum class NodeKind : std::uint8_t {
#define AETHER_NODE_KIND(name, arity) name,
#include "symbolic/node_kinds.def"
#undef AETHER_NODE_KIND
};

const char* KindName(NodeKind kind);

enum class ConstantId : std::uint8_t { Pi };

// What a pattern variable may bind to (see pattern.h).
enum class WildKind : std::uint8_t { Any, Literal };

class Context;
class Node;

class Expr {
public:
    Expr() = default;
    explicit Expr(const Node* node) : node_(node) {}

    const Node* get() const { return node_; }
    const Node* operator->() const { return node_; }
    const Node& operator*() const { return *node_; }
    explicit operator bool() const { return node_ != nullptr; }

    // Identity is structural equality, because nodes are hash-consed.
    friend bool operator==(Expr a, Expr b) { return a.node_ == b.node_; }

private:
    const Node* node_ = nullptr;
};

// Leaf data; which fields are meaningful depends on the kind.
struct Payload {
    Rational value;                       // Literal
    std::int32_t index = 0;               // Uniform, Index, Wild
    std::string name;                     // Parameter
    ConstantId constant = ConstantId::Pi; // Constant
    WildKind wild = WildKind::Any;        // Wild
    bool orthonormal = false;             // Parameter: an orthonormal frame or a unit vector

    friend bool operator==(const Payload&, const Payload&) = default;
};

// A payload with some fields set by `set`, the others default.
template <typename Setter>
Payload WithPayload(Setter set) {
    Payload p;
    set(p);
    return p;
}

class Node {
public:
    NodeKind kind() const { return kind_; }
    const Shape& shape() const { return shape_; }
    std::span<const Expr> operands() const { return operands_; }
    Expr operand(std::size_t i) const { return operands_[i]; }
    std::size_t arity() const { return operands_.size(); }
    const Payload& payload() const { return payload_; }
    const Rational& value() const { return payload_.value; }
    int index() const { return payload_.index; }
    const std::string& name() const { return payload_.name; }
    // Structural hash: deterministic across runs (never derived from addresses).
    std::uint64_t hash() const { return hash_; }
    Context& context() const { return *context_; }
    // Bit i is set when uniform i occurs in this expression (uniform indices are below 64).
    std::uint64_t uniformMask() const { return uniforms_; }

    bool Is(NodeKind kind) const { return kind_ == kind; }
    bool IsLiteral() const { return kind_ == NodeKind::Literal; }
    bool IsLiteral(const Rational& r) const { return IsLiteral() && payload_.value == r; }

private:
    friend class Context;
    Node(Context* context, NodeKind kind, Shape shape, std::vector<Expr> operands, Payload payload,
         std::uint64_t hash, std::uint64_t uniforms)
        : context_(context), kind_(kind), shape_(shape), operands_(std::move(operands)),
          payload_(std::move(payload)), hash_(hash), uniforms_(uniforms) {}

    Context* context_;
    NodeKind kind_;
    Shape shape_;
    std::vector<Expr> operands_;
    Payload payload_;
    std::uint64_t hash_;
    std::uint64_t uniforms_;
};

} // namespace aether::symbolic

template <>
struct std::hash<aether::symbolic::Expr> {
    std::size_t operator()(aether::symbolic::Expr e) const noexcept {
        return std::hash<const void*>()(e.get());
    }
};
