#include "symbolic/derivative.h"

#include "symbolic/context.h"
#include "symbolic/ops.h"

#include <stdexcept>
#include <unordered_map>

namespace aether::symbolic {
namespace {

class Differentiator {
public:
    explicit Differentiator(Expr variable) : variable_(variable), ctx_(variable->context()) {
        if (!variable->shape().IsScalar()
            || !(variable->Is(NodeKind::Uniform) || variable->Is(NodeKind::Parameter))) {
            throw std::invalid_argument("Differentiate: the variable is a scalar leaf");
        }
    }

    Expr D(Expr e) {
        if (variable_->Is(NodeKind::Uniform) && !DependsOn(e, variable_->index())) {
            return Zero(ctx_, e->shape());
        }
        if (auto it = memo_.find(e.get()); it != memo_.end()) {
            return it->second;
        }
        Expr d = Compute(e);
        memo_.emplace(e.get(), d);
        return d;
    }

private:
    Expr Lit(std::int64_t n, std::int64_t d = 1) { return ctx_.Literal(n, d); }

    // a * b, skipping the product when either side is zero.
    Expr Scale(Expr a, Expr b) { return IsZero(a) || IsZero(b) ? Zero(ctx_, b->shape()) : a * b; }

    Expr Sum(std::vector<Expr> terms, Shape shape) {
        std::erase_if(terms, [](Expr t) { return IsZero(t); });
        return terms.empty() ? Zero(ctx_, shape) : Add(std::move(terms));
    }

    // The chain rule for f(x) with f' given: f'(x) * dx.
    Expr Chain(Expr derivativeOfOuter, Expr inner) { return Scale(derivativeOfOuter, D(inner)); }

    Expr Compute(Expr e) {
        const auto op = [&](std::size_t i) { return e->operand(i); };
        switch (e->kind()) {
        case NodeKind::Literal:
        case NodeKind::Constant:
        case NodeKind::Wild:
            return Zero(ctx_, e->shape());
        case NodeKind::Uniform:
        case NodeKind::Parameter:
            return e == variable_ ? Lit(1) : Zero(ctx_, e->shape());
        case NodeKind::Add: {
            std::vector<Expr> terms;
            for (Expr t : e->operands()) {
                terms.push_back(D(t));
            }
            return Sum(std::move(terms), e->shape());
        }
        case NodeKind::Mul: {
            // Product rule over n factors: sum over i of (d factor_i) * (the other factors).
            std::vector<Expr> terms;
            for (std::size_t i = 0; i < e->arity(); ++i) {
                Expr di = D(op(i));
                if (IsZero(di)) {
                    continue;
                }
                std::vector<Expr> factors{di};
                for (std::size_t j = 0; j < e->arity(); ++j) {
                    if (j != i) {
                        factors.push_back(op(j));
                    }
                }
                terms.push_back(Mul(std::move(factors)));
            }
            return Sum(std::move(terms), e->shape());
        }
        case NodeKind::Pow: {
            Expr base = op(0);
            Expr exponent = op(1);
            Expr dBase = Scale(exponent * Pow(base, exponent - 1), D(base));
            if (IsZero(D(exponent))) {
                return dBase;
            }
            // d(b^e) = b^e (e' log b + e b'/b); the first form above is the e' = 0 case.
            return Sum({dBase, Scale(e * Log(base), D(exponent))}, e->shape());
        }
        case NodeKind::Exp:
            return Chain(e, op(0));
        case NodeKind::Log:
            return Chain(Pow(op(0), Rational(-1)), op(0));
        case NodeKind::Expm1:
            return Chain(Exp(op(0)), op(0));
        case NodeKind::Log1p:
            return Chain(Pow(1 + op(0), Rational(-1)), op(0));
        case NodeKind::Sin:
            return Chain(Cos(op(0)), op(0));
        case NodeKind::Cos:
            return Chain(-Sin(op(0)), op(0));
        case NodeKind::Tan:
            return Chain(1 + Pow(e, Rational(2)), op(0));
        case NodeKind::Asin:
            return Chain(Pow(1 - Pow(op(0), Rational(2)), Rational(-1, 2)), op(0));
        case NodeKind::Acos:
            return Chain(-Pow(1 - Pow(op(0), Rational(2)), Rational(-1, 2)), op(0));
        case NodeKind::Atan:
            return Chain(Pow(1 + Pow(op(0), Rational(2)), Rational(-1)), op(0));
        case NodeKind::Atan2: {
            // d atan2(y, x) = (x dy - y dx) / (x^2 + y^2).
            Expr y = op(0);
            Expr x = op(1);
            Expr r2 = Pow(Pow(x, Rational(2)) + Pow(y, Rational(2)), Rational(-1));
            return Sum({Scale(x * r2, D(y)), Scale(-y * r2, D(x))}, e->shape());
        }
        case NodeKind::Abs:
            return Chain(Sign(op(0)), op(0));
        case NodeKind::Sign:
            return Lit(0);
        case NodeKind::Min:
            return Select(Le(op(0), op(1)), D(op(0)), D(op(1)));
        case NodeKind::Max:
            return Select(Le(op(1), op(0)), D(op(0)), D(op(1)));
        case NodeKind::Select: {
            Expr a = D(op(1));
            Expr b = D(op(2));
            return a == b ? a : Select(op(0), a, b);
        }
        case NodeKind::Lt:
        case NodeKind::Le:
        case NodeKind::Eq:
        case NodeKind::Ne:
        case NodeKind::And:
        case NodeKind::Or:
        case NodeKind::Not:
            throw std::invalid_argument("Differentiate: a boolean has no derivative");
        case NodeKind::MakeVector:
        case NodeKind::MakeMatrix: {
            std::vector<Expr> parts;
            for (Expr x : e->operands()) {
                parts.push_back(D(x));
            }
            return Componentwise(e, std::move(parts));
        }
        case NodeKind::Index:
            return Index(D(op(0)), e->index());
        case NodeKind::Dot:
            return ProductRule(Dot, e);
        case NodeKind::Cross:
            return ProductRule(Cross, e);
        case NodeKind::MatVec:
            return ProductRule(MatVec, e);
        case NodeKind::Transpose:
            return Transpose(D(op(0)));
        }
        throw std::logic_error("Differentiate: unknown node kind");
    }

    // d f(a, b) = f(da, b) + f(a, db) for a bilinear f, without the terms whose input is 0.
    Expr ProductRule(Expr (*f)(Expr, Expr), Expr e) {
        Expr a = e->operand(0);
        Expr b = e->operand(1);
        std::vector<Expr> terms;
        if (!IsZero(D(a))) {
            terms.push_back(f(D(a), b));
        }
        if (!IsZero(D(b))) {
            terms.push_back(f(a, D(b)));
        }
        return Sum(std::move(terms), e->shape());
    }

    static Expr Componentwise(Expr e, std::vector<Expr> parts) {
        return e->Is(NodeKind::MakeVector) ? MakeVector(std::move(parts))
                                           : MakeMatrix(std::move(parts));
    }

    Expr variable_;
    Context& ctx_;
    std::unordered_map<const Node*, Expr> memo_;
};

} // namespace

Expr Differentiate(Expr e, Expr variable) {
    return Differentiator(variable).D(e);
}

} // namespace aether::symbolic
