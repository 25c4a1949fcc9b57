// What the text and LaTeX printers share: binding strengths, and the layout of sums and
// products, so that the two forms agree on structure and differ only in notation. Internal to
// the printers.
#pragma once

#include "symbolic/expr.h"
#include "symbolic/rational.h"

#include <functional>
#include <string>
#include <utility>
#include <vector>

namespace aether::symbolic::print_layout {

// Binding strength, loosest first.
enum Prec { kOr = 1, kAnd, kCompare, kSum, kProduct, kUnary, kPower, kAtom };

struct Printed {
    std::string text;
    int prec;
};

// A product as a rational coefficient (its literal factors folded), the other numerator
// factors in order (a literal that does not fold stays one of them), and the denominator:
// each base raised to a negative literal power, with that power negated.
struct ProductLayout {
    Rational coefficient = 1;
    std::vector<Expr> numerator;
    std::vector<std::pair<Expr, Rational>> denominator;
};

ProductLayout LayOutProduct(Expr e);

// A sum's printed terms joined in canonical order, except that negated terms (printed with a
// leading '-') go after the others, so that v1 - v0 does not read -v0 + v1. `group` puts a
// term that binds no tighter than a sum in parentheses.
Printed JoinSum(Expr sum, const std::function<Printed(Expr)>& print,
                const std::function<std::string(const std::string&)>& group);

} // namespace aether::symbolic::print_layout
