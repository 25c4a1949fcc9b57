// A rewrite rule: a left-hand pattern, a replacement (a pattern, or a function of the
// bindings for rules that compute, such as constant folding), an optional predicate, and the
// floating-point condition under which the rewrite is valid. Rule tables, one per node kind,
// list rules in priority order; the first that matches wins (simplify_*.cpp).
#pragma once

#include "symbolic/context.h"
#include "symbolic/pattern.h"
#include "symbolic/range.h"

#include <functional>
#include <string>
#include <vector>

namespace aether::symbolic {

// When a rewrite may be applied to double-precision code. Every rule states one, with a
// comment saying why.
enum class FloatSafety {
    Exact,    // same double for every input (up to the sign of a zero)
    Rounding, // equal in real arithmetic wherever the left side is finite; may round differently
    Domain,   // as Rounding, and the right side is also defined where the left is not (x/x -> 1)
};

// What a predicate or replacement function sees.
struct RuleInput {
    PatternBindings& b;
    Context& ctx;
    RangeAnalysis& ranges;

    Expr operator[](int i) const { return b.wild[static_cast<std::size_t>(i)]; }
    const Rational& Value(int i) const { return (*this)[i]->value(); }
};

struct Rule {
    std::string name;
    Expr lhs;
    Expr rhs;                                      // a pattern, or
    std::function<Expr(const RuleInput&)> compute; // a replacement function
    std::function<bool(const RuleInput&)> when;    // the rule applies only where this holds
    FloatSafety safety = FloatSafety::Rounding;
};

using RuleTable = std::vector<Rule>;

// Helpers for writing tables: `Rewrite("name", lhs, rhs, safety)`, optionally `.When(...)`.
struct RuleBuilder {
    Rule rule;
    RuleBuilder&& When(std::function<bool(const RuleInput&)> p) && {
        rule.when = std::move(p);
        return std::move(*this);
    }
    operator Rule() && { return std::move(rule); }
};

inline RuleBuilder Rewrite(std::string name, Expr lhs, Expr rhs, FloatSafety safety) {
    return {Rule{std::move(name), lhs, rhs, {}, {}, safety}};
}

inline RuleBuilder Rewrite(std::string name, Expr lhs,
                           std::function<Expr(const RuleInput&)> compute, FloatSafety safety) {
    return {Rule{std::move(name), lhs, Expr(), std::move(compute), {}, safety}};
}

// The pattern variables that rule tables are written with: x, y, z, w, s, t match anything,
// c0 and c1 only scalar literals, and cond anything (it is boolean-shaped for building
// select patterns). Each table owns one, whose Context holds the table's patterns.
struct Wilds {
    Context ctx;
    Expr x = ctx.Wild(0);
    Expr y = ctx.Wild(1);
    Expr z = ctx.Wild(2);
    Expr w = ctx.Wild(3);
    Expr c0 = ctx.Wild(4, WildKind::Literal);
    Expr c1 = ctx.Wild(5, WildKind::Literal);
    Expr s = ctx.Wild(6);
    Expr t = ctx.Wild(7);
    Expr cond = ctx.Wild(8, WildKind::Any, Shape::Bool());
    Expr Lit(std::int64_t n, std::int64_t d = 1) { return ctx.Literal(n, d); }
    Expr True() { return ctx.Bool(true); }
    Expr False() { return ctx.Bool(false); }
};

// Indices of those variables, for RuleInput::operator[].
enum WildIndex { kX = 0, kY, kZ, kW, kC0, kC1, kS, kT, kCond };

// f(select(c, x, y)) -> select(c, f(x), f(y)) for a unary f (piecewise hoisting): exact, as
// only the side taken is evaluated. A replacement function over the whole node (bound to x),
// shared by the tables of the unary kinds; it declines for other nodes.
Expr HoistSelect(const RuleInput& in);

// The rule table of each node kind that has one (simplify_<kind>.cpp).
const RuleTable& AddRules();
const RuleTable& MulRules();
const RuleTable& PowRules();
const RuleTable& ExpLogRules();
const RuleTable& TrigRules();
const RuleTable& PiecewiseRules();
const RuleTable& LogicRules();
const RuleTable& VectorRules();

// The table that applies to nodes of `kind` (empty for leaves).
const RuleTable& RulesFor(NodeKind kind);

// The accuracy rewrites (simplify_accuracy.cpp), by node kind.
const RuleTable& AddAccuracyRules();
const RuleTable& LogAccuracyRules();
const RuleTable& PowAccuracyRules();
const RuleTable& AccuracyRulesFor(NodeKind kind);

} // namespace aether::symbolic
