#include "symbolic/jacobian.h"

#include "symbolic/context.h"
#include "symbolic/derivative.h"
#include "symbolic/ops.h"
#include "symbolic/rational_function.h"
#include "symbolic/simplify.h"

#include <algorithm>
#include <stdexcept>

namespace aether::symbolic {
namespace {

class Linearizer {
public:
    std::vector<LinearTerm> terms;

    void Visit(Expr v, Expr scale) {
        Context& ctx = v->context();
        if (IsConstant(v)) {
            Accumulate(v, scale);
            return;
        }
        switch (v->kind()) {
        case NodeKind::Add:
            for (Expr t : v->operands()) {
                Visit(t, scale);
            }
            return;
        case NodeKind::Mul: {
            std::vector<Expr> scalars{scale};
            scalars.insert(scalars.end(), v->operands().begin(), v->operands().end() - 1);
            Visit(v->operands().back(), Mul(std::move(scalars)));
            return;
        }
        case NodeKind::MakeVector:
            for (std::size_t i = 0; i < v->arity(); ++i) {
                std::vector<Expr> axis(v->arity(), ctx.Literal(0));
                axis[i] = ctx.Literal(1);
                Accumulate(MakeVector(std::move(axis)), scale * v->operand(i));
            }
            return;
        case NodeKind::MatVec:
            if (IsConstant(v->operand(0))) {
                Linearizer inner;
                inner.Visit(v->operand(1), ctx.Literal(1));
                for (const LinearTerm& t : inner.terms) {
                    Accumulate(Simplify(MatVec(v->operand(0), t.direction)), scale * t.coefficient);
                }
                return;
            }
            break;
        default:
            break;
        }
        // Anything else: componentwise, over the axes.
        for (int i = 0; i < v->shape().rows; ++i) {
            std::vector<Expr> axis(v->shape().rows, ctx.Literal(0));
            axis[static_cast<std::size_t>(i)] = ctx.Literal(1);
            Accumulate(MakeVector(std::move(axis)), scale * Index(v, i));
        }
    }

private:
    void Accumulate(Expr direction, Expr coefficient) {
        for (LinearTerm& t : terms) {
            if (t.direction == direction) {
                t.coefficient = t.coefficient + coefficient;
                return;
            }
        }
        terms.push_back({direction, coefficient});
    }
};

} // namespace

std::vector<LinearTerm> Linearize(Expr v) {
    if (!v->shape().IsVector()) {
        throw std::invalid_argument("Linearize: a vector expression");
    }
    Linearizer l;
    l.Visit(v, v->context().Literal(1));
    for (LinearTerm& t : l.terms) {
        t.coefficient = Simplify(t.coefficient);
    }
    std::erase_if(l.terms, [](const LinearTerm& t) { return IsZero(t.coefficient); });
    return l.terms;
}

std::vector<LinearTerm> RebaseAffine(std::vector<LinearTerm> terms) {
    if (terms.size() < 2) {
        return terms;
    }
    std::vector<Expr> coefficients;
    for (const LinearTerm& t : terms) {
        coefficients.push_back(t.coefficient);
    }
    Expr sum = SimplifyFully(Add(coefficients));
    if (!IsConstant(sum) || std::all_of(terms.begin(), terms.end(), [](const LinearTerm& t) {
            return IsConstant(t.coefficient);
        })) {
        return terms;
    }
    std::vector<LinearTerm> rebased{{terms.front().direction, sum}};
    for (std::size_t k = 1; k < terms.size(); ++k) {
        rebased.push_back(
            {Simplify(terms[k].direction - terms.front().direction), terms[k].coefficient});
    }
    return rebased;
}

std::vector<Expr> UniformsOf(Expr e) {
    std::vector<Expr> u;
    const std::uint64_t mask = e->uniformMask();
    for (int i = 0; i < 64 && (mask >> i) != 0; ++i) {
        u.push_back(e->context().Uniform(i));
    }
    return u;
}

ExprMatrix Jacobian(const std::vector<Expr>& outputs, const std::vector<Expr>& variables) {
    ExprMatrix j;
    for (Expr f : outputs) {
        std::vector<Expr> row;
        for (Expr v : variables) {
            row.push_back(SimplifyFully(Differentiate(f, v)));
        }
        j.push_back(std::move(row));
    }
    return j;
}

Expr Determinant(const ExprMatrix& m) {
    const std::size_t n = m.size();
    if (n == 1) {
        return m[0][0];
    }
    std::vector<Expr> terms;
    for (std::size_t col = 0; col < n; ++col) {
        ExprMatrix minor;
        for (std::size_t r = 1; r < n; ++r) {
            std::vector<Expr> row;
            for (std::size_t c = 0; c < n; ++c) {
                if (c != col) {
                    row.push_back(m[r][c]);
                }
            }
            minor.push_back(std::move(row));
        }
        Expr term = m[0][col] * Determinant(minor);
        terms.push_back(col % 2 == 0 ? term : -term);
    }
    return Add(std::move(terms));
}

} // namespace aether::symbolic
