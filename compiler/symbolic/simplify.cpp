#include "symbolic/simplify.h"

#include "symbolic/mutator.h"
#include "symbolic/ops.h"
#include "symbolic/rule.h"
#include "symbolic/trace.h"

#include <stdexcept>
#include <unordered_map>

namespace aether::symbolic {
namespace {

// A rule set that keeps rewriting its own output is a bug in a table; this bound turns it
// into an error naming the rules instead of a hang.
constexpr int kMaxRewriteDepth = 400;

using TableSelector = const RuleTable& (*)(NodeKind);

// Applies the tables that `rules` selects, bottom-up, to a fixed point. With `shared`, results
// are also remembered in the Context, so later runs over the same nodes are lookups.
class Simplifier {
public:
    Simplifier(const SimplifyOptions& options, TableSelector rules, bool shared)
        : options_(options), rules_(rules), shared_(shared) {}

    Expr Run(Expr e) {
        if (auto it = memo_.find(e.get()); it != memo_.end()) {
            return it->second;
        }
        // A trace must see every rule fire, so a traced run computes everything afresh.
        std::unordered_map<const Node*, Expr>& known = e->context().SimplifiedForms();
        if (shared_ && !options_.trace && !DerivationTrace::Active()) {
            if (auto it = known.find(e.get()); it != known.end()) {
                return it->second;
            }
        }
        std::vector<Expr> ops;
        bool changed = false;
        for (Expr x : e->operands()) {
            ops.push_back(Run(x));
            changed |= ops.back() != x;
        }
        Expr rebuilt = changed ? Rebuild(e, std::move(ops)) : e;
        Expr result = rebuilt == e ? ApplyRules(e) : Run(rebuilt);
        memo_.emplace(e.get(), result);
        memo_.emplace(result.get(), result);
        if (shared_) {
            known.emplace(e.get(), result);
            known.emplace(result.get(), result);
        }
        return result;
    }

private:
    // The first rule of e's table that matches; e itself when none does.
    Expr ApplyRules(Expr e) {
        Context& ctx = e->context();
        for (const Rule& rule : rules_(e->kind())) {
            PatternBindings b;
            Expr replacement;
            const bool top = e->Is(NodeKind::Add) || e->Is(NodeKind::Mul);
            Match(rule.lhs, e, b, top, [&](PatternBindings& bound) {
                RuleInput in{bound, ctx, ranges_};
                if (rule.when && !rule.when(in)) {
                    return false;
                }
                replacement = rule.compute ? rule.compute(in) : Instantiate(ctx, rule.rhs, bound);
                if (!replacement) {
                    return false;
                }
                if (std::vector<Expr> all = bound.Rest(); !all.empty()) {
                    all.push_back(replacement);
                    replacement = e->Is(NodeKind::Add) ? Add(all) : Mul(all);
                }
                return true;
            });
            if (replacement && replacement != e) {
                if (options_.trace) {
                    options_.trace->push_back(rule.name);
                }
                Trace(TraceKind::Rule, rule.name);
                if (++depth_ > kMaxRewriteDepth) {
                    throw std::logic_error("Simplify: rules do not terminate (last: " + rule.name
                                           + ")");
                }
                Expr result = Run(replacement);
                --depth_;
                return result;
            }
        }
        return e;
    }

    const SimplifyOptions& options_;
    TableSelector rules_;
    bool shared_;
    RangeAnalysis ranges_;
    std::unordered_map<const Node*, Expr> memo_;
    int depth_ = 0;
};

} // namespace

Expr HoistSelect(const RuleInput& in) {
    Expr e = in[kX];
    if (e->arity() != 1 || !e->shape().IsScalar() || !e->operand(0)->Is(NodeKind::Select)) {
        return Expr();
    }
    Expr s = e->operand(0);
    return Select(s->operand(0), Rebuild(e, {s->operand(1)}), Rebuild(e, {s->operand(2)}));
}

const RuleTable& RulesFor(NodeKind kind) {
    static const RuleTable none;
    switch (kind) {
    case NodeKind::Add:
        return AddRules();
    case NodeKind::Mul:
        return MulRules();
    case NodeKind::Pow:
        return PowRules();
    case NodeKind::Exp:
    case NodeKind::Log:
    case NodeKind::Expm1:
    case NodeKind::Log1p:
        return ExpLogRules();
    case NodeKind::Sin:
    case NodeKind::Cos:
    case NodeKind::Tan:
    case NodeKind::Asin:
    case NodeKind::Acos:
    case NodeKind::Atan:
    case NodeKind::Atan2:
        return TrigRules();
    case NodeKind::Abs:
    case NodeKind::Sign:
    case NodeKind::Min:
    case NodeKind::Max:
    case NodeKind::Select:
        return PiecewiseRules();
    case NodeKind::Lt:
    case NodeKind::Le:
    case NodeKind::Eq:
    case NodeKind::Ne:
    case NodeKind::And:
    case NodeKind::Or:
    case NodeKind::Not:
        return LogicRules();
    case NodeKind::MakeVector:
    case NodeKind::MakeMatrix:
    case NodeKind::Index:
    case NodeKind::Dot:
    case NodeKind::Cross:
    case NodeKind::MatVec:
    case NodeKind::Transpose:
        return VectorRules();
    case NodeKind::Literal:
    case NodeKind::Constant:
    case NodeKind::Uniform:
    case NodeKind::Parameter:
    case NodeKind::Wild:
        return none;
    }
    return none;
}

const RuleTable& AccuracyRulesFor(NodeKind kind) {
    static const RuleTable none;
    switch (kind) {
    case NodeKind::Add:
        return AddAccuracyRules();
    case NodeKind::Log:
        return LogAccuracyRules();
    case NodeKind::Pow:
        return PowAccuracyRules();
    default:
        return none;
    }
}

Expr Simplify(Expr e, const SimplifyOptions& options) {
    return Simplifier(options, RulesFor, true).Run(e);
}

Expr RewriteForAccuracy(Expr e, const SimplifyOptions& options) {
    return Simplifier(options, AccuracyRulesFor, false).Run(e);
}

} // namespace aether::symbolic
