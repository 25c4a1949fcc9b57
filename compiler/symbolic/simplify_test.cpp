// One test per simplifier rule: the rule fires on its example, gives the expected form, and the
// rewritten expression has the value of the original at random points (so a rule that is not
// an identity fails here). Every rule of every table must have an example.
#include "symbolic/context.h"
#include "symbolic/evaluate.h"
#include "symbolic/ops.h"
#include "symbolic/printer.h"
#include "symbolic/rule.h"
#include "symbolic/simplify.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <functional>
#include <random>
#include <set>

using namespace aether::symbolic;

namespace {

struct Names {
    Context& ctx;
    Expr u0 = ctx.Uniform(0);
    Expr u1 = ctx.Uniform(1);
    Expr a = ctx.Parameter("a");
    Expr b = ctx.Parameter("b");
    Expr q = ctx.Parameter("q", Shape::Bool());
    Expr v = ctx.Parameter("v", Shape::Vector(3));
    Expr w = ctx.Parameter("w", Shape::Vector(3));
    Expr m = ctx.Parameter("M", Shape::Matrix(3));
    Expr f = ctx.Parameter("F", Shape::Matrix(3), true);
    Expr dir = ctx.Parameter("d", Shape::Vector(3), true);
    Expr c = Lt(u0, u1);
    Expr L(std::int64_t n, std::int64_t d = 1) { return ctx.Literal(n, d); }
    Expr Vec(Expr x, Expr y, Expr z) { return MakeVector({x, y, z}); }
};

struct Example {
    const char* rule;
    std::function<Expr(Names&)> input;
    const char* expected;
};

// clang-format off
const std::vector<Example> kExamples = {
    {"add-fold", [](Names& n) { return n.L(1, 2) + n.L(1, 3); }, "5/6"},
    {"add-zero", [](Names& n) { return n.u0 + n.L(0); }, "u0"},
    {"add-self", [](Names& n) { return n.u0 + n.u0; }, "2 * u0"},
    {"add-like-term", [](Names& n) { return n.u0 + 3 * n.u0; }, "4 * u0"},
    {"add-like-terms", [](Names& n) { return 2 * n.u0 * n.u1 + 3 * n.u1 * n.u0; }, "5 * u0 * u1"},
    {"add-factor", [](Names& n) { return Sqrt(n.a) - n.u0 * Sqrt(n.a); }, "sqrt(a) * (1 - u0)"},
    {"add-one-plus-expm1", [](Names& n) { return 1 + Expm1(n.u0); }, "exp(u0)"},
    {"add-polar-residual", [](Names& n) { return Pow(n.u0 * Cos(Atan2(n.b, n.a)) - n.a, n.L(2)) + Pow(n.u0 * Sin(Atan2(n.b, n.a)) - n.b, n.L(2)); }, "(u0 - sqrt(a^2 + b^2))^2"},
    {"add-pythagoras", [](Names& n) { return Pow(Sin(n.u0), n.L(2)) + Pow(Cos(n.u0), n.L(2)); }, "1"},
    {"add-pythagoras-scaled", [](Names& n) { return n.a * Pow(Sin(n.u0), n.L(2)) + n.a * Pow(Cos(n.u0), n.L(2)); }, "a"},
    {"add-one-minus-sin2", [](Names& n) { return 1 - Pow(Sin(n.u0), n.L(2)); }, "cos(u0)^2"},
    {"add-one-minus-cos2", [](Names& n) { return 1 - Pow(Cos(n.u0), n.L(2)); }, "sin(u0)^2"},
    {"add-select", [](Names& n) { return Select(n.c, n.u0, n.a) + Select(n.c, n.L(1), n.u1); }, "select(u0 < u1, 1 + u0, u1 + a)"},
    {"add-cancel-over-denominator", [](Names& n) { return 1 + (n.u0 - Pow(n.a, n.L(2))) / Pow(n.a, n.L(2)); }, "u0 / a^2"},
    {"add-vectors", [](Names& n) { return n.Vec(n.u0, n.L(1), n.a) + n.Vec(n.u1, n.L(2), n.a); }, "vec3(u0 + u1, 3, 2 * a)"},
    {"mul-fold", [](Names& n) { return 2 * n.L(3, 4); }, "3/2"},
    {"mul-one", [](Names& n) { return n.u0 * n.L(1); }, "u0"},
    {"mul-zero", [](Names& n) { return n.u0 * n.L(0) * n.v; }, "vec3(0, 0, 0)"},
    {"mul-self", [](Names& n) { return n.u0 * n.u0; }, "u0^2"},
    {"mul-power-base", [](Names& n) { return n.u0 * Sqrt(n.u0); }, "u0^(3/2)"},
    {"mul-powers", [](Names& n) { return Pow(n.u0, n.a) * Pow(n.u0, n.b); }, "u0^(a + b)"},
    {"mul-distribute-literal", [](Names& n) { return 2 * (n.u0 + n.a); }, "2 * u0 + 2 * a"},
    {"mul-exp", [](Names& n) { return Exp(n.u0) * Exp(n.u1); }, "exp(u0 + u1)"},
    {"mul-tan", [](Names& n) { return Sin(n.u0) / Cos(n.u0); }, "tan(u0)"},
    {"mul-select", [](Names& n) { return Select(n.c, n.u0, n.L(2)) * Select(n.c, n.u1, n.a); }, "select(u0 < u1, u0 * u1, 2 * a)"},
    {"mul-literal-select", [](Names& n) { return -Select(n.q, n.a, n.u0); }, "select(q, -a, -u0)"},
    {"mul-into-zero-select", [](Names& n) { return n.a * Select(n.q, n.u0, n.L(0)) + n.a * Select(n.q, n.u1, n.L(0)); }, "select(q, u0 * a + u1 * a, 0)"},
    {"sin-period", [](Names& n) { return Sin(n.u0 + 2 * n.ctx.Pi()); }, "sin(u0)"},
    {"cos-period", [](Names& n) { return Cos(n.u0 - 4 * n.ctx.Pi()); }, "cos(u0)"},
    {"mul-polar-x", [](Names& n) { return Sqrt(Pow(n.a, n.L(2)) + Pow(n.b, n.L(2))) * Cos(Atan2(n.b, n.a)); }, "a"},
    {"mul-polar-y", [](Names& n) { return Sqrt(Pow(n.a, n.L(2)) + Pow(n.b, n.L(2))) * Sin(Atan2(n.b, n.a)); }, "b"},
    {"mul-scale-vector", [](Names& n) { return n.u0 * n.Vec(n.L(1), n.u1, n.a); }, "vec3(u0, u0 * u1, u0 * a)"},
    {"pow-fold", [](Names& n) { return Sqrt(n.L(4, 9)); }, "2/3"},
    {"pow-even-negated", [](Names& n) { return Pow(-n.u0 - n.a, n.L(2)); }, "(u0 + a)^2"},
    {"pow-one", [](Names& n) { return Pow(n.u0, n.L(1)); }, "u0"},
    {"pow-zero", [](Names& n) { return Pow(n.u0, n.L(0)); }, "1"},
    {"pow-base-one", [](Names& n) { return Pow(n.L(1), n.u0); }, "1"},
    {"pow-pow", [](Names& n) { return Pow(Sqrt(n.u0), n.L(2)); }, "u0"},
    {"pow-pow-even", [](Names& n) { return Sqrt(Pow(n.a, n.L(2))); }, "abs(a)"},
    {"pow-product", [](Names& n) { return Pow(2 * n.a, n.L(2)); }, "4 * a^2"},
    {"pow-exp", [](Names& n) { return Pow(Exp(n.u0), n.a); }, "exp(u0 * a)"},
    {"pow-select", [](Names& n) { return Pow(Select(n.c, n.u0, n.a), n.L(2)); }, "select(u0 < u1, u0^2, a^2)"},
    {"exp-zero", [](Names& n) { return Exp(n.L(0)); }, "1"},
    {"log-one", [](Names& n) { return Log(n.L(1)); }, "0"},
    {"exp-log", [](Names& n) { return Exp(Log(n.a)); }, "a"},
    {"log-exp", [](Names& n) { return Log(Exp(n.a)); }, "a"},
    {"log-pow", [](Names& n) { return Log(Pow(1 + n.u0, n.a)); }, "a * log(1 + u0)"},
    {"exp-scaled-log", [](Names& n) { return Exp(2 * Log(n.a)); }, "a^2"},
    {"hoist-select-exp-log", [](Names& n) { return Exp(Select(n.c, n.u0, n.a)); }, "select(u0 < u1, exp(u0), exp(a))"},
    {"hoist-select-trig", [](Names& n) { return Sin(Select(n.q, n.u0, n.a)); }, "select(q, sin(u0), sin(a))"},
    {"hoist-select-abs-sign", [](Names& n) { return Abs(Select(n.q, n.a, n.b)); }, "select(q, abs(a), abs(b))"},
    {"sin-zero", [](Names& n) { return Sin(n.L(0)); }, "0"},
    {"cos-zero", [](Names& n) { return Cos(n.L(0)); }, "1"},
    {"tan-zero", [](Names& n) { return Tan(n.L(0)); }, "0"},
    {"asin-zero", [](Names& n) { return Asin(n.L(0)); }, "0"},
    {"acos-one", [](Names& n) { return Acos(n.L(1)); }, "0"},
    {"atan-zero", [](Names& n) { return Atan(n.L(0)); }, "0"},
    {"sin-odd", [](Names& n) { return Sin(-n.u0); }, "-sin(u0)"},
    {"cos-even", [](Names& n) { return Cos(-2 * n.u0); }, "cos(2 * u0)"},
    {"tan-odd", [](Names& n) { return Tan(-n.u0); }, "-tan(u0)"},
    {"asin-odd", [](Names& n) { return Asin(-n.u0); }, "-asin(u0)"},
    {"atan-odd", [](Names& n) { return Atan(-n.a); }, "-atan(a)"},
    {"sin-asin", [](Names& n) { return Sin(Asin(n.u0)); }, "u0"},
    {"cos-acos", [](Names& n) { return Cos(Acos(n.u0)); }, "u0"},
    {"tan-atan", [](Names& n) { return Tan(Atan(n.a)); }, "a"},
    {"cos-asin", [](Names& n) { return Cos(Asin(n.u0)); }, "sqrt(1 - u0^2)"},
    {"sin-acos", [](Names& n) { return Sin(Acos(n.u0)); }, "sqrt(1 - u0^2)"},
    {"sin-atan", [](Names& n) { return Sin(Atan(n.a)); }, "a / sqrt(1 + a^2)"},
    {"cos-atan", [](Names& n) { return Cos(Atan(n.a)); }, "1 / sqrt(1 + a^2)"},
    {"tan-asin", [](Names& n) { return Tan(Asin(n.u0)); }, "u0 / sqrt(1 - u0^2)"},
    {"tan-acos", [](Names& n) { return Tan(Acos(n.u0)); }, "sqrt(1 - u0^2) / u0"},
    {"asin-sin", [](Names& n) { return Asin(Sin(n.u0)); }, "u0"},
    {"acos-cos", [](Names& n) { return Acos(Cos(2 * n.u0)); }, "2 * u0"},
    {"atan-tan", [](Names& n) { return Atan(Tan(n.u0)); }, "u0"},
    {"atan2-polar", [](Names& n) { return Atan2((1 + n.u1) * Sin(2 * n.u0), (1 + n.u1) * Cos(2 * n.u0)); }, "2 * u0"},
    {"atan2-unit", [](Names& n) { return Atan2(Sin(n.u0), Cos(n.u0)); }, "u0"},
    {"abs-fold", [](Names& n) { return Abs(n.L(-3, 2)); }, "3/2"},
    {"abs-nonnegative", [](Names& n) { return Abs(n.u0 * n.u1); }, "u0 * u1"},
    {"abs-nonpositive", [](Names& n) { return Abs(-1 - n.u0); }, "1 + u0"},
    {"abs-negated", [](Names& n) { return Abs(-3 * n.a); }, "abs(3 * a)"},
    {"sign-positive", [](Names& n) { return Sign(1 + n.u0); }, "1"},
    {"sign-negative", [](Names& n) { return Sign(-1 - n.u0); }, "-1"},
    {"sign-zero", [](Names& n) { return Sign(n.L(0)); }, "0"},
    {"min-self", [](Names& n) { return Min(n.a, n.a); }, "a"},
    {"max-self", [](Names& n) { return Max(n.a, n.a); }, "a"},
    {"min-ordered-first", [](Names& n) { return Min(n.u0, n.L(2)); }, "u0"},
    {"min-ordered-second", [](Names& n) { return Min(n.L(2), n.u0); }, "u0"},
    {"max-ordered-first", [](Names& n) { return Max(n.u0, n.L(2)); }, "2"},
    {"max-ordered-second", [](Names& n) { return Max(n.L(2), n.u0); }, "2"},
    {"select-true", [](Names& n) { return Select(n.ctx.Bool(true), n.a, n.b); }, "a"},
    {"select-false", [](Names& n) { return Select(n.ctx.Bool(false), n.a, n.b); }, "b"},
    {"select-same", [](Names& n) { return Select(n.q, n.a, n.a); }, "a"},
    {"select-not", [](Names& n) { return Select(Not(n.q), n.a, n.b); }, "select(q, b, a)"},
    {"select-prune-then", [](Names& n) { return Select(n.q, Select(n.q, n.a, n.b), n.u0); }, "select(q, a, u0)"},
    {"select-prune-else", [](Names& n) { return Select(n.q, n.u0, Select(n.q, n.a, n.b)); }, "select(q, u0, b)"},
    {"select-true-side", [](Names& n) { return Select(n.q, n.ctx.Bool(true), n.c); }, "q || u0 < u1"},
    {"select-false-side", [](Names& n) { return Select(n.q, n.c, n.ctx.Bool(false)); }, "q && u0 < u1"},
    {"lt-fold", [](Names& n) { return Lt(n.L(1), n.L(2)); }, "true"},
    {"le-fold", [](Names& n) { return Le(n.L(2), n.L(1)); }, "false"},
    {"eq-fold", [](Names& n) { return Eq(n.L(1, 2), n.L(2, 4)); }, "true"},
    {"ne-fold", [](Names& n) { return Ne(n.L(1, 2), n.L(2, 4)); }, "false"},
    {"lt-self", [](Names& n) { return Lt(n.a, n.a); }, "false"},
    {"le-self", [](Names& n) { return Le(n.a, n.a); }, "true"},
    {"eq-self", [](Names& n) { return Eq(n.a, n.a); }, "true"},
    {"ne-self", [](Names& n) { return Ne(n.a, n.a); }, "false"},
    {"lt-range-true", [](Names& n) { return Lt(n.u0, n.L(2)); }, "true"},
    {"lt-range-false", [](Names& n) { return Lt(n.L(2), n.u0); }, "false"},
    {"le-range-true", [](Names& n) { return Le(n.L(0), n.u0); }, "true"},
    {"le-range-false", [](Names& n) { return Le(n.L(2), n.u0); }, "false"},
    {"and-true", [](Names& n) { return And(n.q, n.ctx.Bool(true)); }, "q"},
    {"and-false", [](Names& n) { return And(n.ctx.Bool(false), n.q); }, "false"},
    {"and-self", [](Names& n) { return And(n.q, n.q); }, "q"},
    {"and-contradiction", [](Names& n) { return And(Not(n.q), n.q); }, "false"},
    {"and-absorb", [](Names& n) { return And(n.q, And(n.c, n.q)); }, "q && u0 < u1"},
    {"or-false", [](Names& n) { return Or(n.q, n.ctx.Bool(false)); }, "q"},
    {"or-true", [](Names& n) { return Or(n.ctx.Bool(true), n.q); }, "true"},
    {"or-self", [](Names& n) { return Or(n.q, n.q); }, "q"},
    {"or-excluded-middle", [](Names& n) { return Or(n.q, Not(n.q)); }, "true"},
    {"or-absorb", [](Names& n) { return Or(n.q, Or(n.c, n.q)); }, "q || u0 < u1"},
    {"not-true", [](Names& n) { return Not(n.ctx.Bool(true)); }, "false"},
    {"not-false", [](Names& n) { return Not(n.ctx.Bool(false)); }, "true"},
    {"not-not", [](Names& n) { return Not(Not(n.q)); }, "q"},
    {"not-lt", [](Names& n) { return Not(Lt(n.a, n.b)); }, "b <= a"},
    {"not-le", [](Names& n) { return Not(Le(n.a, n.b)); }, "b < a"},
    {"not-eq", [](Names& n) { return Not(Eq(n.a, n.b)); }, "a != b"},
    {"not-ne", [](Names& n) { return Not(Ne(n.a, n.b)); }, "a == b"},
    {"index-of-vector", [](Names& n) { return Index(n.Vec(n.u0, n.a, n.L(1)), 1); }, "a"},
    {"index-of-matrix", [](Names& n) { return Index(MakeMatrix({n.v, n.w, n.v}), 1); }, "w"},
    {"index-of-sum", [](Names& n) { return Index(n.v + n.w, 0); }, "v[0] + w[0]"},
    {"index-of-product", [](Names& n) { return Index(n.u0 * n.v, 2); }, "u0 * v[2]"},
    {"index-of-cross", [](Names& n) { return Index(Cross(n.v, n.w), 0); }, "v[1] * w[2] - v[2] * w[1]"},
    {"index-of-matvec", [](Names& n) { return Index(MatVec(n.m, n.v), 0); }, "v[0] * M[0][0] + v[1] * M[1][0] + v[2] * M[2][0]"},
    {"index-of-transpose", [](Names& n) { return Index(Index(Transpose(n.m), 1), 2); }, "M[2][1]"},
    {"index-of-select", [](Names& n) { return Index(Select(n.q, n.v, n.w), 0); }, "select(q, v[0], w[0])"},
    {"dot-frame", [](Names& n) { return Dot(Index(n.f, 0), Index(n.f, 1)) + Dot(Index(n.f, 2), Index(n.f, 2)); }, "1"},
    {"dot-unit", [](Names& n) { return Dot(n.dir, n.dir) * n.a; }, "a"},
    {"dot-of-components", [](Names& n) { return Dot(n.Vec(n.u0, n.L(1), n.L(0)), n.v); }, "u0 * v[0] + v[1]"},
    {"dot-scalars-out", [](Names& n) { return Dot(n.u0 * n.v, n.w); }, "u0 * dot(v, w)"},
    {"dot-distribute", [](Names& n) { return Dot(n.u0 * n.v + n.w, n.w); }, "u0 * dot(v, w) + dot(w, w)"},
    {"dot-order", [](Names& n) { return Dot(n.w, n.v); }, "dot(v, w)"},
    {"cross-self", [](Names& n) { return Cross(n.v, n.v); }, "vec3(0, 0, 0)"},
    {"cross-order", [](Names& n) { return Cross(n.w, n.v); }, "-cross(v, w)"},
    {"cross-scalars-out", [](Names& n) { return Cross(n.u0 * n.v, n.w); }, "u0 * cross(v, w)"},
    {"cross-of-components", [](Names& n) { return Cross(n.Vec(n.L(1), n.L(0), n.L(0)), n.Vec(n.L(0), n.L(1), n.L(0))); }, "vec3(0, 0, 1)"},
    {"matvec-of-components", [](Names& n) { return MatVec(n.m, n.Vec(n.u0, n.L(0), n.L(1))); }, "u0 * M[0] + M[2]"},
    {"matvec-frame-inverse", [](Names& n) { return ToLocal(n.f, ToWorld(n.f, n.v)); }, "v"},
    {"transpose-transpose", [](Names& n) { return Transpose(Transpose(n.m)); }, "M"},
    {"vector-of-components", [](Names& n) { return n.Vec(Index(n.v, 0), Index(n.v, 1), Index(n.v, 2)); }, "v"},
};
// clang-format on

// A random orthonormal frame (Gram-Schmidt of random columns), for the F parameter.
Value RandomFrame(std::mt19937_64& rng) {
    std::normal_distribution<double> g;
    double c[3][3];
    for (auto& col : c) {
        for (double& x : col) {
            x = g(rng);
        }
    }
    for (int i = 0; i < 3; ++i) {
        for (int j = 0; j < i; ++j) {
            const double d = c[i][0] * c[j][0] + c[i][1] * c[j][1] + c[i][2] * c[j][2];
            for (int k = 0; k < 3; ++k) {
                c[i][k] -= d * c[j][k];
            }
        }
        const double len = std::sqrt(c[i][0] * c[i][0] + c[i][1] * c[i][1] + c[i][2] * c[i][2]);
        for (int k = 0; k < 3; ++k) {
            c[i][k] /= len;
        }
    }
    Value v{Shape::Matrix(3), {}};
    for (int i = 0; i < 9; ++i) {
        v[i] = c[i / 3][i % 3];
    }
    return v;
}

Bindings RandomBindings(std::mt19937_64& rng) {
    std::uniform_real_distribution<double> unit(0, 1);
    std::uniform_real_distribution<double> sym(-2, 2);
    Bindings b;
    b.uniforms = {unit(rng), unit(rng)};
    b.parameters["a"] = Value::Scalar(sym(rng));
    b.parameters["b"] = Value::Scalar(sym(rng));
    b.parameters["q"] = Value{Shape::Bool(), {unit(rng) < 0.5 ? 0.0 : 1.0}};
    b.parameters["v"] = Value::Vector({sym(rng), sym(rng), sym(rng)});
    b.parameters["w"] = Value::Vector({sym(rng), sym(rng), sym(rng)});
    Value m{Shape::Matrix(3), {}};
    for (int i = 0; i < 9; ++i) {
        m[i] = sym(rng);
    }
    b.parameters["M"] = m;
    b.parameters["F"] = RandomFrame(rng);
    const Value frame = RandomFrame(rng);
    b.parameters["d"] = Value::Vector({frame[0], frame[1], frame[2]});
    return b;
}

std::set<std::string> AllRuleNames() {
    std::set<std::string> names;
    for (const RuleTable* table :
         {&AddRules(), &MulRules(), &PowRules(), &ExpLogRules(), &TrigRules(), &PiecewiseRules(),
          &LogicRules(), &VectorRules()}) {
        for (const Rule& rule : *table) {
            names.insert(rule.name);
        }
    }
    return names;
}

} // namespace

TEST_CASE("every simplifier rule fires on its example and preserves its value", "[symbolic]") {
    std::mt19937_64 rng(7);
    for (const Example& example : kExamples) {
        Context ctx;
        Names n{ctx};
        Expr input = example.input(n);
        std::vector<std::string> trace;
        Expr output = Simplify(input, {&trace});
        INFO("rule " << example.rule << ": " << ToString(input) << " -> " << ToString(output));
        CHECK(std::find(trace.begin(), trace.end(), example.rule) != trace.end());
        CHECK(ToString(output) == example.expected);
        // Where the input is finite, the output has its value: the rules are identities.
        // 1e-9 relative is far above the few roundings a rule may change and far below any
        // real difference at random points.
        for (int i = 0; i < 20; ++i) {
            const Bindings b = RandomBindings(rng);
            const Value x = Evaluate(input, b);
            const Value y = Evaluate(output, b);
            for (int k = 0; k < x.shape.Size(); ++k) {
                if (std::isfinite(x[k])) {
                    CHECK(std::fabs(x[k] - y[k]) <= 1e-9 * std::max(1.0, std::fabs(x[k])));
                }
            }
        }
    }
}

TEST_CASE("every simplifier rule has an example", "[symbolic]") {
    std::set<std::string> tested;
    for (const Example& e : kExamples) {
        tested.insert(e.rule);
    }
    for (const std::string& name : AllRuleNames()) {
        INFO(name);
        CHECK(tested.count(name) == 1);
    }
    CHECK(tested.size() == AllRuleNames().size());
}

TEST_CASE("the simplifier returns the original node when nothing applies", "[symbolic]") {
    Context ctx;
    Expr e = Sin(ctx.Uniform(0)) + ctx.Parameter("a");
    CHECK(Simplify(e) == e);
}

TEST_CASE("the simplifier reaches a fixed point", "[symbolic]") {
    Context ctx;
    Expr u0 = ctx.Uniform(0);
    Expr e = (u0 + 1) * (u0 + 1) - Pow(u0 + 1, ctx.Literal(2)) + Sqrt(Pow(Exp(u0), ctx.Literal(2)));
    Expr s = Simplify(e);
    CHECK(ToString(s) == "exp(u0)");
    CHECK(Simplify(s) == s);
}

TEST_CASE("simplified forms are kept per context; a traced run still sees every rule",
          "[symbolic]") {
    Context ctx;
    Expr u = ctx.Uniform(0);
    Expr e = Pow(Sin(u), ctx.Literal(2)) + Pow(Cos(u), ctx.Literal(2));
    Expr first = Simplify(e);
    CHECK(first->IsLiteral(Rational(1)));
    CHECK(ctx.SimplifiedForms().at(e.get()) == first);
    CHECK(Simplify(e) == first);
    std::vector<std::string> trace;
    CHECK(Simplify(e, {&trace}) == first);
    CHECK(std::find(trace.begin(), trace.end(), "add-pythagoras") != trace.end());
}
