#include "symbolic/pattern.h"

#include "symbolic/context.h"
#include "symbolic/mutator.h"
#include "symbolic/ops.h"

#include <cstdint>
#include <utility>

namespace aether::symbolic {
namespace {

bool SameLeaf(Expr p, Expr e) {
    return p->kind() == e->kind() && p->shape() == e->shape() && p->payload() == e->payload();
}

bool BindWild(Expr p, Expr e, PatternBindings& b, MatchAccept accept) {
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
              MatchAccept accept) {
    if (i == ps.size()) {
        return accept(b);
    }
    return Match(ps[i], es[i], b, false,
                 [&](PatternBindings& b2) { return MatchSeq(ps, es, i + 1, b2, accept); });
}

// Which of an expression's operands a partial match has taken: a bit set, held inline for
// sums and products of up to 64 operands (matching runs for every rule at every such node, so
// it should not allocate).
class TakenOperands {
public:
    explicit TakenOperands(std::size_t n) : far_(n > 64 ? (n + 63) / 64 : 0) {}

    bool operator[](std::size_t j) const {
        return ((far_.empty() ? near_ : far_[j / 64]) >> (j % 64)) & 1;
    }
    void Flip(std::size_t j) {
        (far_.empty() ? near_ : far_[j / 64]) ^= std::uint64_t{1} << (j % 64);
    }

private:
    std::uint64_t near_ = 0;
    std::vector<std::uint64_t> far_;
};

} // namespace

// Matches the commutative operands `ps` against a subset of `es` (marked in `used`).
class CommutativeMatcher {
public:
    CommutativeMatcher(NodeKind kind, std::span<const Expr> ps, std::span<const Expr> es, bool top)
        : kind_(kind), ps_(ps), es_(es), used_(es.size()), top_(top) {
        for (std::size_t i = 0; i < ps.size() && !top; ++i) {
            if (ps[i]->Is(NodeKind::Wild) && ps[i]->payload().wild == WildKind::Any
                && ps.size() < es.size()) {
                absorber_ = i;
                break;
            }
        }
    }

    bool Run(PatternBindings& b, MatchAccept accept) { return Assign(0, b, accept); }

    // The operands not taken by the match being accepted.
    std::vector<Expr> Left() const {
        std::vector<Expr> left;
        Left(left);
        return left;
    }

private:
    // The pattern operands other than the absorber are matched one to one, in order.
    bool Assign(std::size_t i, PatternBindings& b, MatchAccept accept) {
        if (i == absorber_) {
            ++i;
        }
        if (i == ps_.size()) {
            return Finish(b, accept);
        }
        for (std::size_t j = 0; j < es_.size(); ++j) {
            if (used_[j]) {
                continue;
            }
            used_.Flip(j);
            const bool ok = Match(ps_[i], es_[j], b, false,
                                  [&](PatternBindings& b2) { return Assign(i + 1, b2, accept); });
            used_.Flip(j);
            if (ok) {
                return true;
            }
        }
        return false;
    }

    void Left(std::vector<Expr>& left) const {
        left.clear();
        for (std::size_t j = 0; j < es_.size(); ++j) {
            if (!used_[j]) {
                left.push_back(es_[j]);
            }
        }
    }

    // Whether the operands left over are exactly `ops`, in order.
    bool LeftAre(std::span<const Expr> ops) const {
        std::size_t k = 0;
        for (std::size_t j = 0; j < es_.size(); ++j) {
            if (!used_[j] && (k == ops.size() || es_[j] != ops[k++])) {
                return false;
            }
        }
        return k == ops.size();
    }

    bool Finish(PatternBindings& b, MatchAccept accept) {
        const bool absorbing = absorber_ < ps_.size();
        const std::size_t leftCount = es_.size() - (ps_.size() - (absorbing ? 1 : 0));
        if (absorbing) {
            if (leftCount == 0) {
                return false;
            }
            Expr absorber = ps_[absorber_];
            // Compare with an existing binding without building the rest (the hot path of
            // like-term rules over long sums): both sides are in canonical order.
            if (Expr bound = b.wild[static_cast<std::size_t>(absorber->index())]) {
                const bool same = bound->Is(kind_) ? LeftAre(bound->operands())
                                                   : leftCount == 1 && LeftAre({&bound, 1});
                return same && accept(b);
            }
            Left(rest_);
            Expr rest = rest_.size() == 1 ? rest_.front()
                                          : (kind_ == NodeKind::Add ? Add(rest_) : Mul(rest_));
            return BindWild(absorber, rest, b, accept);
        }
        if (leftCount > 0 && !top_) {
            return false;
        }
        const CommutativeMatcher* saved = std::exchange(b.top, leftCount > 0 ? this : nullptr);
        const bool accepted = accept(b);
        b.top = saved;
        return accepted;
    }

    NodeKind kind_;
    std::span<const Expr> ps_;
    std::span<const Expr> es_;
    TakenOperands used_;
    bool top_;
    std::size_t absorber_ = static_cast<std::size_t>(-1); // index into ps_, or none
    std::vector<Expr> rest_;                              // scratch for an absorber's operands
};

std::vector<Expr> PatternBindings::Rest() const {
    return top ? top->Left() : std::vector<Expr>();
}

bool Match(Expr p, Expr e, PatternBindings& b, bool top, MatchAccept accept) {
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
