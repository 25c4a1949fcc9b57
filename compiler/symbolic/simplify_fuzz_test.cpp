// Random expressions through the simplifier: the result must have the input's value wherever
// the input is finite (in the spirit of Halide's simplifier fuzzer). Fixed seeds; expressions
// are kept small and well conditioned (no catastrophic cancellation by construction: leaves are
// in [0, 1] or [1, 2], divisions are by expressions bounded away from 0), so a relative
// difference above 1e-9 is a wrong rewrite, not rounding.
#include "symbolic/context.h"
#include "symbolic/evaluate.h"
#include "symbolic/ops.h"
#include "symbolic/printer.h"
#include "symbolic/rational_function.h"
#include "symbolic/simplify.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <random>

using namespace aether::symbolic;

namespace {

// A positive expression in [1, ~10], built from u0, u1 (in [0, 1)) and a (in [1, 2]).
Expr RandomPositive(Context& ctx, std::mt19937_64& rng, int depth) {
    std::uniform_int_distribution<int> pick(0, depth <= 0 ? 2 : 9);
    Expr leaves[] = {1 + ctx.Uniform(0), 1 + ctx.Uniform(1), ctx.Parameter("a")};
    const int choice = pick(rng);
    if (choice < 3) {
        return leaves[choice];
    }
    Expr x = RandomPositive(ctx, rng, depth - 1);
    Expr y = RandomPositive(ctx, rng, depth - 1);
    switch (choice) {
    case 3:
        return x + y;
    case 4:
        return x * y;
    case 5:
        return x / y + 1;
    case 6:
        return Sqrt(x * y);
    case 7:
        return 2 + Sin(x) * Cos(y);
    case 8:
        return Pow(x, ctx.Literal(2)) + Exp(-y);
    default:
        return 1 + Pow(Sin(x), ctx.Literal(2)) + Pow(Cos(x), ctx.Literal(2)) * y;
    }
}

} // namespace

TEST_CASE("simplifying random expressions preserves their values", "[symbolic]") {
    std::mt19937_64 rng(99);
    std::uniform_real_distribution<double> unit(0, 1);
    int simplified = 0;
    for (int trial = 0; trial < 300; ++trial) {
        Context ctx;
        Expr e = RandomPositive(ctx, rng, 4);
        Expr s = Simplify(e);
        Expr f = SimplifyFully(e);
        simplified += s != e;
        INFO(ToString(e) << "\n -> " << ToString(s) << "\n -> " << ToString(f));
        for (int i = 0; i < 5; ++i) {
            Bindings b{{unit(rng), unit(rng)}, {{"a", Value::Scalar(1 + unit(rng))}}};
            const double x = EvaluateScalar(e, b);
            CHECK(std::fabs(EvaluateScalar(s, b) - x) <= 1e-9 * std::fabs(x));
            CHECK(std::fabs(EvaluateScalar(f, b) - x) <= 1e-9 * std::fabs(x));
        }
    }
    CHECK(simplified > 100); // the generator does produce simplifiable input
}
