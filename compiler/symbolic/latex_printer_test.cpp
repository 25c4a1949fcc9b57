#include "symbolic/context.h"
#include "symbolic/latex_printer.h"
#include "symbolic/ops.h"

#include <catch2/catch.hpp>

using namespace aether::symbolic;

TEST_CASE("LaTeX typesets fractions, roots, powers and subscripts", "[symbolic][latex]") {
    Context ctx;
    Expr u0 = ctx.Uniform(0);
    Expr x = ctx.Parameter("x", Shape::Vector(3));
    CHECK(ToLatex(Sqrt(1 - u0) / ctx.Pi()) == "\\frac{\\sqrt{1 - u_{0}}}{\\pi}");
    CHECK(ToLatex(Index(x, 2) / ctx.Pi()) == "\\frac{\\mathit{x}_{2}}{\\pi}");
    CHECK(ToLatex(Pow(u0, Rational(3))) == "u_{0}^{3}");
    CHECK(ToLatex(ctx.Literal(-1, 2)) == "-\\frac{1}{2}");
    CHECK(ToLatex(ctx.Parameter("cos_max")) == "\\mathit{cos\\_max}");
}

TEST_CASE("LaTeX keeps the grouping of the text form", "[symbolic][latex]") {
    Context ctx;
    Expr u0 = ctx.Uniform(0), u1 = ctx.Uniform(1);
    CHECK(ToLatex(2 * ctx.Pi() * u1) == "2 \\cdot \\pi \\cdot u_{1}");
    // Factors come in canonical order (atoms before sums), as in the text form.
    CHECK(ToLatex((u0 + u1) * u1) == "u_{1} \\cdot \\left(u_{0} + u_{1}\\right)");
    CHECK(ToLatex((u0 + u1) / ctx.Pi()) == "\\frac{u_{0} + u_{1}}{\\pi}");
    CHECK(ToLatex(Select(Lt(u0, u1), u0, u1))
          == "\\begin{cases}u_{0} & \\text{if } u_{0} < u_{1} \\\\ u_{1} & "
             "\\text{otherwise}\\end{cases}");
}
