#include "symbolic/pattern.h"

#include "symbolic/context.h"
#include "symbolic/mutator.h"
#include "symbolic/ops.h"

#include <algorithm>
#include <utility>

namespace aether::symbolic {
namespace {

using Accept = std::function<bool(PatternBindings&)>;

bool SameLeaf(Expr p, Expr e) {
    return p->kind() == e->kind() && p->shape() == e->shape() && p->payload() == e->payload();
}

bool BindWild(Expr p, Expr e, PatternBindings& b, const Accept& accept) {
    if (p->payload().wild == WildKind::Literal && !(e->IsLiteral() && e->shape().IsScalar())) {
        return false;
    }
    Expr& slot = b.wild[static_cast<std::size_t>(p->index())];
    if (slot) {
        return slot == e && accept(b);
    }
    slot = e;
    if (accept(b)) {
        return true;
    }
    slot = Expr();
    return false;
}

bool MatchSeq(std::span<const Expr> ps, std::span<const Expr> es, std::size_t i, PatternBindings& b,
              const Accept& accept) {
    if (i == ps.size()) {
        return accept(b);
    }
    return Match(ps[i], es[i], b, false,
                 [&](PatternBindings& b2) { return MatchSeq(ps, es, i + 1, b2, accept); });
}

// Matches the commutative operands `ps` against a subset of `es` (marked in `used`).
class CommutativeMatcher {
public:
    CommutativeMatcher(NodeKind kind, std::span<const Expr> ps, std::span<const Expr> es, bool top)
        : kind_(kind), es_(es), used_(es.size(), false), top_(top) {
        for (Expr p : ps) {
            if (!top && !absorber_ && p->Is(NodeKind::Wild) && p->payload().wild == WildKind::Any
                && ps.size() < es.size()) {
                absorber_ = p;
            } else {
                fixed_.push_back(p);
            }
        }
    }

    bool Run(PatternBindings& b, const Accept& accept) { return Assign(0, b, accept); }

private:
    bool Assign(std::size_t k, PatternBindings& b, const Accept& accept) {
        if (k == fixed_.size()) {
            return Finish(b, accept);
        }
        for (std::size_t j = 0; j < es_.size(); ++j) {
            if (used_[j]) {
                continue;
            }
            used_[j] = true;
            const bool ok = Match(fixed_[k], es_[j], b, false,
                                  [&](PatternBindings& b2) { return Assign(k + 1, b2, accept); });
            used_[j] = false;
            if (ok) {
                return true;
            }
        }
        return false;
    }

    bool Finish(PatternBindings& b, const Accept& accept) {
        std::vector<Expr> left;
        for (std::size_t j = 0; j < es_.size(); ++j) {
            if (!used_[j]) {
                left.push_back(es_[j]);
            }
        }
        if (absorber_) {
            if (left.empty()) {
                return false;
            }
            // Compare with an existing binding without building the rest (the hot path of
            // like-term rules over long sums): both sides are in canonical order.
            if (Expr bound = b.wild[static_cast<std::size_t>(absorber_->index())]) {
                const bool same = bound->Is(kind_) ? std::ranges::equal(bound->operands(), left)
                                                   : left.size() == 1 && left.front() == bound;
                return same && accept(b);
            }
            Expr rest =
                left.size() == 1 ? left.front() : (kind_ == NodeKind::Add ? Add(left) : Mul(left));
            return BindWild(absorber_, rest, b, accept);
        }
        if (!left.empty() && !top_) {
            return false;
        }
        std::vector<Expr> saved = std::exchange(b.rest, left);
        if (accept(b)) {
            return true;
        }
        b.rest = std::move(saved);
        return false;
    }

    NodeKind kind_;
    std::span<const Expr> es_;
    std::vector<bool> used_;
    bool top_;
    Expr absorber_;
    std::vector<Expr> fixed_;
};

} // namespace

bool Match(Expr p, Expr e, PatternBindings& b, bool top, const Accept& accept) {
    if (p->Is(NodeKind::Wild)) {
        return BindWild(p, e, b, accept);
    }
    if (p->kind() != e->kind()) {
        return false;
    }
    if (p->arity() == 0) {
        return SameLeaf(p, e) && accept(b);
    }
    if (p->Is(NodeKind::Add) || p->Is(NodeKind::Mul) || p->Is(NodeKind::And)
        || p->Is(NodeKind::Or)) {
        if (p->arity() > e->arity()) {
            return false;
        }
        return CommutativeMatcher(p->kind(), p->operands(), e->operands(), top).Run(b, accept);
    }
    if (p->arity() != e->arity() || p->payload().index != e->payload().index) {
        return false;
    }
    return MatchSeq(p->operands(), e->operands(), 0, b, accept);
}

Expr Instantiate(Context& ctx, Expr p, const PatternBindings& b) {
    switch (p->kind()) {
    case NodeKind::Wild:
        return b.wild[static_cast<std::size_t>(p->index())];
    case NodeKind::Literal:
        return p->shape().IsBool() ? ctx.Bool(!p->value().IsZero()) : ctx.Literal(p->value());
    case NodeKind::Constant:
        return ctx.Pi();
    case NodeKind::Uniform:
        return ctx.Uniform(p->index());
    case NodeKind::Parameter:
        return ctx.Parameter(p->name(), p->shape(), p->payload().orthonormal);
    default: {
        std::vector<Expr> ops;
        for (Expr x : p->operands()) {
            ops.push_back(Instantiate(ctx, x, b));
        }
        return Rebuild(p, std::move(ops));
    }
    }
}

} // namespace aether::symbolic
