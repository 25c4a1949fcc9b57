#include "symbolic/print_layout.h"

namespace aether::symbolic::print_layout {

ProductLayout LayOutProduct(Expr e) {
    ProductLayout layout;
    auto factor = [&](Expr x) {
        if (x->IsLiteral()) {
            // An unsimplified product may have several literals; they print as one.
            if (const auto product = Mul(layout.coefficient, x->value())) {
                layout.coefficient = *product;
                return;
            }
        } else if (x->Is(NodeKind::Pow) && x->operand(1)->IsLiteral()
                   && x->operand(1)->value().IsNegative()) {
            layout.denominator.emplace_back(x->operand(0), Negate(x->operand(1)->value()));
            return;
        }
        layout.numerator.push_back(x);
    };
    if (e->Is(NodeKind::Mul)) {
        for (Expr x : e->operands()) {
            factor(x);
        }
    } else {
        factor(e);
    }
    return layout;
}

Printed JoinSum(Expr sum, const std::function<Printed(Expr)>& print,
                const std::function<std::string(const std::string&)>& group) {
    std::vector<Printed> positive;
    std::vector<Printed> negative;
    for (Expr t : sum->operands()) {
        Printed term = print(t);
        const bool negated = term.prec == kUnary && term.text.starts_with("-");
        (negated ? negative : positive).push_back(std::move(term));
    }
    std::string s;
    for (const Printed& term : positive) {
        const std::string text = term.prec <= kSum ? group(term.text) : term.text;
        s += s.empty() ? text : " + " + text;
    }
    for (const Printed& term : negative) {
        s += s.empty() ? term.text : " - " + term.text.substr(1);
    }
    return {s, kSum};
}

} // namespace aether::symbolic::print_layout
