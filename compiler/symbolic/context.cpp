#include "symbolic/context.h"

#include <stdexcept>

namespace aether::symbolic {
namespace {

std::uint64_t Mix(std::uint64_t h, std::uint64_t v) {
    // splitmix64 finaliser over the running hash: cheap and well distributed.
    h ^= v + 0x9e3779b97f4a7c15ULL + (h << 6) + (h >> 2);
    h ^= h >> 30;
    h *= 0xbf58476d1ce4e5b9ULL;
    h ^= h >> 27;
    return h;
}

std::uint64_t HashOf(NodeKind kind, Shape shape, const std::vector<Expr>& operands,
                     const Payload& p) {
    std::uint64_t h = Mix(static_cast<std::uint64_t>(kind), shape.rows * 16u + shape.cols);
    h = Mix(h, static_cast<std::uint64_t>(shape.element));
    h = Mix(h, static_cast<std::uint64_t>(p.value.num()));
    h = Mix(h, static_cast<std::uint64_t>(p.value.den()));
    h = Mix(h, static_cast<std::uint64_t>(p.index));
    h = Mix(h, std::hash<std::string>()(p.name));
    h = Mix(h, static_cast<std::uint64_t>(p.constant) * 4 + static_cast<std::uint64_t>(p.wild) * 2
                   + p.orthonormal);
    for (Expr e : operands) {
        h = Mix(h, e->hash());
    }
    return h;
}

} // namespace

const char* KindName(NodeKind kind) {
    switch (kind) {
#define AETHER_NODE_KIND(name, arity)                                                              \
    case NodeKind::name:                                                                           \
        return #name;
#include "symbolic/node_kinds.def"
#undef AETHER_NODE_KIND
    }
    return "?";
}

Expr Context::Make(NodeKind kind, Shape shape, std::vector<Expr> operands, Payload payload) {
    const std::uint64_t h = HashOf(kind, shape, operands, payload);
    auto [first, last] = byHash_.equal_range(h);
    for (auto it = first; it != last; ++it) {
        const Node* n = it->second;
        if (n->kind() == kind && n->shape() == shape && n->payload() == payload
            && std::equal(operands.begin(), operands.end(), n->operands().begin(),
                          n->operands().end())) {
            return Expr(n);
        }
    }
    std::uint64_t uniforms = kind == NodeKind::Uniform ? std::uint64_t{1} << payload.index : 0;
    for (Expr e : operands) {
        uniforms |= e->uniformMask();
    }
    const Node& node = nodes_.emplace_back(
        Node(this, kind, shape, std::move(operands), std::move(payload), h, uniforms));
    byHash_.emplace(h, &node);
    return Expr(&node);
}

Expr Context::Literal(const Rational& value) {
    return Make(NodeKind::Literal, Shape::Scalar(), {},
                WithPayload([&](Payload& p) { p.value = value; }));
}

Expr Context::Bool(bool value) {
    return Make(NodeKind::Literal, Shape::Bool(), {},
                WithPayload([&](Payload& p) { p.value = Rational(value ? 1 : 0); }));
}

Expr Context::Pi() {
    return Make(NodeKind::Constant, Shape::Scalar(), {},
                WithPayload([&](Payload& p) { p.constant = ConstantId::Pi; }));
}

Expr Context::Uniform(int index) {
    if (index < 0 || index >= 64) {
        throw std::invalid_argument("Uniform: index outside [0, 64)");
    }
    return Make(NodeKind::Uniform, Shape::Scalar(), {},
                WithPayload([&](Payload& p) { p.index = index; }));
}

Expr Context::Parameter(const std::string& name, Shape shape, bool orthonormal) {
    if (orthonormal && shape.IsScalar()) {
        throw std::invalid_argument("Parameter: a scalar cannot be a frame or a direction");
    }
    return Make(NodeKind::Parameter, shape, {}, WithPayload([&](Payload& p) {
                    p.name = name;
                    p.orthonormal = orthonormal;
                }));
}

Expr Context::Wild(int index, WildKind kind, Shape shape) {
    return Make(NodeKind::Wild, shape, {}, WithPayload([&](Payload& p) {
                    p.index = index;
                    p.wild = kind;
                }));
}

std::optional<SourceTag> Context::SourceTagOf(Expr e) const {
    if (auto it = tags_.find(e.get()); it != tags_.end()) {
        return it->second;
    }
    return std::nullopt;
}

} // namespace aether::symbolic
