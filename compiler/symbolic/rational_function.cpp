#include "symbolic/rational_function.h"

#include "symbolic/canonical_order.h"
#include "symbolic/context.h"
#include "symbolic/cost.h"
#include "symbolic/mutator.h"
#include "symbolic/ops.h"
#include "symbolic/range.h"
#include "symbolic/simplify.h"

#include <algorithm>
#include <cstdlib>
#include <initializer_list>
#include <map>
#include <optional>
#include <stdexcept>
#include <unordered_map>
#include <utility>
#include <vector>

namespace aether::symbolic {
namespace {

// Thrown when a coefficient overflows or an expansion grows too large; Together then gives
// up and returns its input.
struct TooLarge {};

// Beyond this many terms an expanded form is never the cheaper one, and expanding further
// would cost more than deriving a strategy may (milliseconds).
constexpr std::size_t kMaxTerms = 200;

Rational Checked(std::optional<Rational> r) {
    if (!r) {
        throw TooLarge{};
    }
    return *r;
}

// base -> exponent, sorted by base in canonical order; no zero exponents.
using Monomial = std::vector<std::pair<Expr, Rational>>;

bool MonomialLess(const Monomial& a, const Monomial& b) {
    const std::size_t n = std::min(a.size(), b.size());
    for (std::size_t i = 0; i < n; ++i) {
        if (int c = CompareCanonical(a[i].first, b[i].first)) {
            return c < 0;
        }
        if (!(a[i].second == b[i].second)) {
            return b[i].second < a[i].second; // higher powers first
        }
    }
    return a.size() > b.size();
}

struct MonomialOrder {
    bool operator()(const Monomial& a, const Monomial& b) const { return MonomialLess(a, b); }
};

// monomial -> non-zero coefficient; begin() is the leading term.
using Polynomial = std::map<Monomial, Rational, MonomialOrder>;

Monomial Times(const Monomial& a, const Monomial& b, const Rational& power = 1) {
    Monomial r;
    std::size_t i = 0;
    std::size_t j = 0;
    while (i < a.size() || j < b.size()) {
        int c = i == a.size() ? 1 : j == b.size() ? -1 : CompareCanonical(a[i].first, b[j].first);
        if (c < 0) {
            r.push_back(a[i++]);
        } else if (c > 0) {
            r.emplace_back(b[j].first, Checked(Mul(b[j].second, power)));
            ++j;
        } else {
            Rational e = Checked(Add(a[i].second, Checked(Mul(b[j].second, power))));
            if (!e.IsZero()) {
                r.emplace_back(a[i].first, e);
            }
            ++i;
            ++j;
        }
    }
    return r;
}

// M is Monomial, const or not: a temporary monomial is moved into p.
template <typename M>
void AddTerm(Polynomial& p, M&& m, const Rational& c) {
    if (c.IsZero()) {
        return;
    }
    auto [it, inserted] = p.try_emplace(std::forward<M>(m), c);
    if (!inserted) {
        it->second = Checked(Add(it->second, c));
        if (it->second.IsZero()) {
            p.erase(it);
        }
    }
    if (p.size() > kMaxTerms) {
        throw TooLarge{};
    }
}

Polynomial Constant(const Rational& c) {
    Polynomial p;
    AddTerm(p, Monomial{}, c);
    return p;
}

void AddTo(Polynomial& r, const Polynomial& b) {
    for (const auto& [m, c] : b) {
        AddTerm(r, m, c);
    }
}

Polynomial Plus(const Polynomial& a, const Polynomial& b) {
    Polynomial r = a;
    AddTo(r, b);
    return r;
}

Polynomial Times(const Polynomial& a, const Polynomial& b) {
    Polynomial r;
    for (const auto& [ma, ca] : a) {
        for (const auto& [mb, cb] : b) {
            AddTerm(r, Times(ma, mb), Checked(Mul(ca, cb)));
        }
    }
    return r;
}

Polynomial Power(const Polynomial& p, std::int64_t k) {
    Polynomial r = Constant(1);
    for (std::int64_t i = 0; i < k; ++i) {
        r = Times(r, p);
    }
    return r;
}

bool IsMonomial(const Polynomial& p) {
    return p.size() == 1;
}
bool IsOne(const Polynomial& p) {
    return p.size() == 1 && p.begin()->first.empty() && p.begin()->second.IsOne();
}

struct Fraction {
    Polynomial num = Constant(0);
    Polynomial den = Constant(1);
};

class Normaliser {
public:
    explicit Normaliser(Context& ctx) : ctx_(ctx) {}

    // The reference stays valid: the memo's elements never move. (Converting e's parts never
    // converts e itself, which would recurse without end.)
    const Fraction& Convert(Expr e) {
        if (auto it = memo_.find(e.get()); it != memo_.end()) {
            return it->second;
        }
        Fraction f = Settle(Compute(e));
        return memo_.emplace(e.get(), std::move(f)).first->second;
    }

    Expr ToExpr(const Fraction& f) {
        Expr num = ToExpr(f.num);
        return IsOne(f.den) ? num : num * Pow(ToExpr(f.den), Rational(-1));
    }

private:
    Expr ToExpr(const Polynomial& p) {
        std::vector<Expr> terms;
        for (const auto& [m, c] : p) {
            std::vector<Expr> factors{ctx_.Literal(c)};
            for (const auto& [base, exponent] : m) {
                factors.push_back(exponent.IsOne() ? base : Pow(base, exponent));
            }
            terms.push_back(Mul(std::move(factors)));
        }
        return terms.empty() ? ctx_.Literal(0) : Add(std::move(terms));
    }

    Fraction Atom(Expr e, const Rational& exponent = 1) {
        Fraction f;
        f.num = Polynomial{};
        AddTerm(f.num, Monomial{{e, exponent}}, 1);
        return f;
    }

    // Operands of an atom are normalised too, so that equal atoms are one node.
    Expr NormaliseOperands(Expr e) {
        std::vector<Expr> ops;
        bool changed = false;
        for (Expr x : e->operands()) {
            ops.push_back(x->shape().IsScalar() ? Simplify(ToExpr(Convert(x))) : x);
            changed |= ops.back() != x;
        }
        return changed ? Simplify(Rebuild(e, std::move(ops))) : e;
    }

    Fraction Compute(Expr e) {
        switch (e->kind()) {
        case NodeKind::Literal: {
            Fraction f;
            f.num = Constant(e->value());
            return f;
        }
        case NodeKind::Add: {
            Fraction sum;
            for (Expr t : e->operands()) {
                const Fraction& f = Convert(t);
                if (sum.den == f.den) {
                    AddTo(sum.num, f.num);
                } else {
                    sum.num = Plus(Times(sum.num, f.den), Times(f.num, sum.den));
                    sum.den = Times(sum.den, f.den);
                }
                sum = Settle(std::move(sum));
            }
            return sum;
        }
        case NodeKind::Mul: {
            Fraction product;
            product.num = Constant(1);
            for (Expr x : e->operands()) {
                const Fraction& f = Convert(x);
                product.num = Times(product.num, f.num);
                product.den = Times(product.den, f.den);
                product = Settle(std::move(product));
            }
            return product;
        }
        case NodeKind::Pow:
            return ConvertPower(e);
        default: {
            Expr atom = NormaliseOperands(e);
            return atom->IsLiteral() ? Convert(atom) : Atom(atom);
        }
        }
    }

    Fraction ConvertPower(Expr e) {
        Expr exponent = e->operand(1);
        if (!exponent->IsLiteral()) {
            return Atom(NormaliseOperands(e));
        }
        const Rational r = exponent->value();
        const Fraction& base = Convert(e->operand(0));
        if (r.IsInteger() && std::abs(r.num()) <= 8) {
            Fraction f;
            const std::int64_t k = std::abs(r.num());
            f.num = Power(r.IsNegative() ? base.den : base.num, k);
            f.den = Power(r.IsNegative() ? base.num : base.den, k);
            if (f.den.empty()) {
                return Atom(NormaliseOperands(e)); // a power of zero: leave it to evaluation
            }
            return f;
        }
        // A fractional power of a fraction distributes over numerator and denominator, and
        // over the factors of a monomial, when those are non-negative (pow-product's rule).
        Fraction f;
        f.num = PowerOf(base.num, r);
        f.den = PowerOf(base.den, r);
        if (f.num.empty() || f.den.empty()) {
            Expr b = Simplify(ToExpr(base));
            return Atom(b, r);
        }
        return f;
    }

    // p^r as a polynomial (a monomial, or one atom), or empty when it does not distribute.
    Polynomial PowerOf(const Polynomial& p, const Rational& r) {
        if (IsOne(p)) {
            return p;
        }
        if (!IsMonomial(p)) {
            // p = m q with m the common monomial: (m q)^r = m^r q^r when both are
            // non-negative (4u - 4u^2 = 4u (1 - u)).
            auto [m, q] = SplitContent(p);
            Rational c = q.begin()->second;
            q = Scale(q, c);
            Expr atom = Simplify(ToExpr(q));
            if (!ranges_.IsNonNegative(atom)) {
                // The other sign may be the non-negative one: 4 - 4u = -4 (u - 1).
                c = Negate(c);
                q = Scale(q, Rational(-1));
                atom = Simplify(ToExpr(q));
                if (!ranges_.IsNonNegative(atom)) {
                    return {};
                }
            }
            Polynomial content;
            AddTerm(content, m, c);
            Polynomial powered = m.empty() && c.IsOne() ? Constant(1) : PowerOf(content, r);
            if (powered.empty()) {
                return {};
            }
            Polynomial result;
            for (const auto& [mp, cp] : powered) {
                AddTerm(result, Times(mp, {{atom, r}}), cp);
            }
            return result;
        }
        const auto& [m, c] = *p.begin();
        if (c.IsNegative()) {
            return {};
        }
        for (const auto& [b, exponent] : m) {
            if (!ranges_.IsNonNegative(b)) {
                return {};
            }
        }
        Monomial powered = Times({}, m, r);
        Rational coefficient = 1;
        if (auto exact = Pow(c, r)) {
            coefficient = *exact;
        } else {
            powered = Times(powered, {{ctx_.Literal(c), r}});
        }
        Polynomial q;
        AddTerm(q, powered, coefficient);
        return q;
    }

    // Lowest terms: negative exponents cleared, integer powers of sums expanded, the common
    // monomial factor cancelled, exact polynomial quotients taken, the denominator monic.
    Fraction Settle(Fraction f) {
        if (f.num.empty()) {
            return Fraction{};
        }
        ClearNegativeExponents(f);
        ExpandSums(f.num);
        ExpandSums(f.den);
        CancelMonomial(f);
        ExactQuotient(f);
        // A monic denominator, negated if that makes it provably non-negative (the sign then
        // sits in the numerator, where splitting a root over the fraction does not need it).
        Rational lead = f.den.begin()->second;
        if (ranges_.Of(ToExpr(f.den)).hi / lead.ToDouble() <= 0 && f.den.size() > 1) {
            lead = Negate(lead);
        }
        if (!lead.IsOne()) {
            f.num = Scale(f.num, lead);
            f.den = Scale(f.den, lead);
        }
        return f;
    }

    static Polynomial Scale(const Polynomial& p, const Rational& divisor) {
        Polynomial r;
        for (const auto& [m, c] : p) {
            AddTerm(r, m, Checked(Div(c, divisor)));
        }
        return r;
    }

    static Polynomial TimesMonomial(const Polynomial& p, const Monomial& m) {
        Polynomial r;
        for (const auto& [mp, c] : p) {
            AddTerm(r, Times(mp, m), c);
        }
        return r;
    }

    // The per-base minimum exponent over all terms of both polynomials.
    static Monomial Content(const Fraction& f) { return Content({&f.num, &f.den}); }

    static Monomial Content(std::initializer_list<const Polynomial*> polynomials) {
        // base -> its lowest exponent and the number of terms it occurs in
        std::map<Expr, std::pair<Rational, std::size_t>, decltype(&CanonicalLess)> lowest(
            &CanonicalLess);
        std::size_t terms = 0;
        for (const Polynomial* p : polynomials) {
            for (const auto& [m, c] : *p) {
                ++terms;
                for (const auto& [b, e] : m) {
                    auto [it, inserted] = lowest.try_emplace(b, e, 0);
                    if (!inserted && e < it->second.first) {
                        it->second.first = e;
                    }
                    ++it->second.second;
                }
            }
        }
        Monomial g;
        for (const auto& [b, entry] : lowest) {
            const auto& [e, count] = entry;
            // A base missing from some term has exponent 0 there.
            const Rational low = count == terms ? e : std::min(e, Rational(0));
            if (!low.IsZero()) {
                g.emplace_back(b, low);
            }
        }
        return g;
    }

    void ClearNegativeExponents(Fraction& f) {
        Monomial clear;
        for (const auto& [b, e] : Content(f)) {
            if (e.IsNegative()) {
                clear.emplace_back(b, Negate(e));
            }
        }
        if (!clear.empty()) {
            f.num = TimesMonomial(f.num, clear);
            f.den = TimesMonomial(f.den, clear);
        }
    }

    void CancelMonomial(Fraction& f) {
        Monomial g;
        for (const auto& [b, e] : Content(f)) {
            if (!e.IsNegative()) {
                g.emplace_back(b, Negate(e));
            }
        }
        if (!g.empty()) {
            f.num = TimesMonomial(f.num, g);
            f.den = TimesMonomial(f.den, g);
        }
    }

    // A base that ExpandSums multiplies out.
    bool Expands(Expr b, const Rational& e) {
        return b->Is(NodeKind::Add) && e.IsInteger() && e.num() > 0 && e.num() <= 8
               && IsOne(Convert(b).den);
    }

    // Sums raised to a positive integer power inside a term are multiplied out. Most
    // polynomials have none, and are left as they are.
    void ExpandSums(Polynomial& p) {
        const bool any = std::ranges::any_of(p, [&](const auto& term) {
            return std::ranges::any_of(term.first,
                                       [&](const auto& f) { return Expands(f.first, f.second); });
        });
        if (any) {
            p = Expanded(p);
        }
    }

    Polynomial Expanded(const Polynomial& p) {
        Polynomial r;
        for (const auto& [m, c] : p) {
            Polynomial term = Constant(c);
            Monomial rest;
            for (const auto& [b, e] : m) {
                if (Expands(b, e)) {
                    term = Times(term, Power(Convert(b).num, e.num()));
                } else {
                    rest.emplace_back(b, e);
                }
            }
            for (const auto& [mt, ct] : term) {
                AddTerm(r, Times(mt, rest), ct);
            }
        }
        return r;
    }

    // p = m * q with m the monomial common to p's terms.
    static std::pair<Monomial, Polynomial> SplitContent(const Polynomial& p) {
        Monomial m;
        Monomial inverse;
        for (const auto& [b, e] : Content({&p})) {
            if (!e.IsNegative()) {
                m.emplace_back(b, e);
                inverse.emplace_back(b, Negate(e));
            }
        }
        return {m, TimesMonomial(p, inverse)};
    }

    static Polynomial FromMonomial(const Monomial& m) {
        Polynomial p;
        AddTerm(p, m, 1);
        return p;
    }

    // If the denominator's non-monomial part divides the numerator's exactly (or the other way
    // round), divide.
    void ExactQuotient(Fraction& f) {
        if (f.den.size() <= 1) {
            return; // a monomial denominator: its non-monomial part is 1
        }
        auto [gn, pn] = SplitContent(f.num);
        auto [gd, pd] = SplitContent(f.den);
        if (pd.size() > 1) {
            if (auto q = Divide(pn, pd)) {
                f.num = TimesMonomial(*q, gn);
                f.den = FromMonomial(gd);
                return;
            }
        }
        if (pn.size() > 1 && pd.size() > 1) {
            if (auto q = Divide(pd, pn)) {
                f.num = FromMonomial(gn);
                f.den = TimesMonomial(*q, gd);
            }
        }
    }

    // a / b when b divides a exactly, by leading terms; for a monomial order, b | a implies
    // lt(b) | lt(a) at every step, so a non-divisible leading term proves inexactness.
    static std::optional<Polynomial> Divide(Polynomial a, const Polynomial& b) {
        Polynomial q;
        const auto& [lb, cb] = *b.begin();
        for (int steps = 0; !a.empty(); ++steps) {
            if (steps > 200) {
                return std::nullopt;
            }
            const auto [la, ca] = *a.begin();
            Monomial t = Times(la, lb, Rational(-1));
            for (const auto& [base, e] : t) {
                if (e.IsNegative()) {
                    return std::nullopt;
                }
            }
            const Rational c = Checked(Div(ca, cb));
            AddTerm(q, t, c);
            for (const auto& [mb, cbi] : b) {
                AddTerm(a, Times(t, mb), Negate(Checked(Mul(c, cbi))));
            }
        }
        return q;
    }

    Context& ctx_;
    RangeAnalysis ranges_;
    std::unordered_map<const Node*, Fraction> memo_;
};

} // namespace

Expr Together(Expr e) {
    if (!e->shape().IsScalar()) {
        return e;
    }
    try {
        Normaliser n(e->context());
        return Simplify(n.ToExpr(n.Convert(e)));
    } catch (const TooLarge&) {
        return e;
    }
}

Expr SimplifyFully(Expr e) {
    std::unordered_map<const Node*, Expr>& known = e->context().FullySimplifiedForms();
    if (auto it = known.find(e.get()); it != known.end()) {
        return it->second;
    }
    Expr simple = Simplify(e);
    Expr together = Together(simple);
    Expr result = Cost(together) < Cost(simple) ? together : simple;
    known.emplace(e.get(), result);
    return result;
}

} // namespace aether::symbolic
