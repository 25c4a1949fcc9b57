// One test per accuracy rule: the rule fires on its example, the result has the example's
// value at random points, and at the example's ill-conditioned point the rewritten form in
// float is within a few ulps of the truth where the original form is not.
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

// Examples in a vector use v = (a, a, 1).
struct Example {
    const char* rule;
    std::function<Expr(Context&, Expr a)> input;
    const char* expected;
    double a; // where the input cancels
};

Bindings At(double a) {
    Bindings b;
    b.parameters["a"] = Value::Scalar(a);
    b.parameters["v"] = Value::Vector({a, a, 1});
    return b;
}

Expr L(Context& ctx, std::int64_t n) {
    return ctx.Literal(n);
}

// clang-format off
const std::vector<Example> kExamples = {
    {"dot-over-square-minus-one", [](Context& c, Expr) { Expr v = c.Parameter("v", Shape::Vector(3)); return Dot(v, v) / Pow(Index(v, 2), L(c, 2)) - 1; }, "(v[0]^2 + v[1]^2) / v[2]^2", 1e-3},
    {"one-minus-dot-over-square", [](Context& c, Expr) { Expr v = c.Parameter("v", Shape::Vector(3)); return 1 - Dot(v, v) / Pow(Index(v, 2), L(c, 2)); }, "-(v[0]^2 + v[1]^2) / v[2]^2", 1e-3},
    {"exp-minus-one", [](Context&, Expr a) { return Exp(a) - 1; }, "expm1(a)", 1e-5},
    {"one-minus-exp", [](Context&, Expr a) { return 1 - Exp(a); }, "-expm1(a)", 1e-5},
    {"one-minus-reciprocal", [](Context&, Expr a) { return 1 - Pow(1 + a, Rational(-1)); }, "a / (1 + a)", 1e-5},
    {"one-minus-reciprocal-unbounded", [](Context&, Expr a) { return 1 - Pow(1 + Exp(a), Rational(-1)); }, "1 / (1 + 1 / exp(a))", -11.5},
    {"difference-of-squares", [](Context& c, Expr a) { return 1 - Pow(a, L(c, 2)); }, "(1 - a) * (1 + a)", 1 - 1e-4},
    {"one-minus-inverse-square", [](Context& c, Expr a) { return 1 - Pow(a, L(c, -2)); }, "-(1 - a) * (1 + a) / a^2", 1 - 1e-5},
    {"inverse-square-minus-one", [](Context& c, Expr a) { return Pow(a, L(c, -2)) - 1; }, "(1 - a) * (1 + a) / a^2", 1 - 1e-5},
    {"one-minus-power", [](Context&, Expr a) { return 1 - Pow(a, a); }, "-expm1(a * log(a))", 1 - 1e-4},
    {"power-minus-one", [](Context&, Expr a) { return Pow(a, a) - 1; }, "expm1(a * log(a))", 1 - 1e-4},
    {"power-of-cosine", [](Context& c, Expr a) { Expr v = c.Parameter("v", Shape::Vector(3)); return Pow(Index(v, 2) / Sqrt(Dot(v, v)), 1 / a); }, "exp(-log1p((v[0]^2 + v[1]^2) / v[2]^2) / (2 * a))", 1e-3},
    {"log-one-plus", [](Context&, Expr a) { return Log(1 + a); }, "log1p(a)", 1e-5},
};
// clang-format on

std::set<std::string> AllAccuracyRuleNames() {
    std::set<std::string> names;
    for (const RuleTable* table : {&AddAccuracyRules(), &LogAccuracyRules(), &PowAccuracyRules()}) {
        for (const Rule& rule : *table) {
            names.insert(rule.name);
        }
    }
    return names;
}

// Distance in floats, as a double so that far-apart values do not overflow.
double UlpsApart(float x, float y) {
    return std::fabs(static_cast<double>(x) - static_cast<double>(y))
           / static_cast<double>(std::nextafter(std::fabs(y), INFINITY) - std::fabs(y));
}

} // namespace

TEST_CASE("every accuracy rule fires on its example, keeps its value and gains accuracy",
          "[symbolic]") {
    std::mt19937_64 rng(11);
    std::uniform_real_distribution<double> moderate(0.2, 0.8);
    for (const Example& example : kExamples) {
        Context ctx;
        Expr a = ctx.Parameter("a");
        // The rewrites apply to simplified expressions (the builders leave 1 - 1 as 1 + -1 * 1).
        Expr input = Simplify(example.input(ctx, a));
        std::vector<std::string> trace;
        Expr output = RewriteForAccuracy(input, {&trace});
        INFO("rule " << example.rule << ": " << ToString(input) << " -> " << ToString(output));
        CHECK(std::find(trace.begin(), trace.end(), example.rule) != trace.end());
        CHECK(ToString(output) == example.expected);
        // An identity: 1e-12 relative at moderate points, where neither form cancels.
        for (int i = 0; i < 50; ++i) {
            const Bindings b = At(moderate(rng));
            const double x = EvaluateScalar(input, b);
            CHECK(std::fabs(x - EvaluateScalar(output, b)) <= 1e-12 * std::fabs(x));
        }
        // At the ill-conditioned point the double evaluation of the rewritten form is the
        // truth to ~1e-16, far below a float ulp. The rewritten form in float stays within 4
        // ulps of it; the original loses at least 2^7 ulps (each example point is one where the
        // original cancels more than 10 bits and its rounding error is not by chance small).
        const Bindings b = At(static_cast<float>(example.a));
        const float truth = static_cast<float>(EvaluateScalar(output, b));
        CHECK(UlpsApart(EvaluateScalarFloat(output, b), truth) <= 4);
        CHECK(UlpsApart(EvaluateScalarFloat(input, b), truth) >= 128);
    }
}

TEST_CASE("every accuracy rule has an example", "[symbolic]") {
    std::set<std::string> tested;
    for (const Example& e : kExamples) {
        tested.insert(e.rule);
    }
    CHECK(tested == AllAccuracyRuleNames());
}

TEST_CASE("accuracy rewrites leave expressions without cancellation alone", "[symbolic]") {
    Context ctx;
    Expr a = ctx.Parameter("a");
    Expr e = Exp(a) + 2 * Log(a) + Pow(a, ctx.Literal(2));
    CHECK(RewriteForAccuracy(e) == e);
}
