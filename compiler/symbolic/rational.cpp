#include "symbolic/rational.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <stdexcept>
#include <utility>

namespace aether::symbolic {
namespace {

constexpr std::int64_t kMin = std::numeric_limits<std::int64_t>::min();

std::optional<std::int64_t> CheckedMul(std::int64_t a, std::int64_t b) {
    std::int64_t r = 0;
    if (__builtin_mul_overflow(a, b, &r) || r == kMin) {
        return std::nullopt;
    }
    return r;
}

std::optional<std::int64_t> CheckedAdd(std::int64_t a, std::int64_t b) {
    std::int64_t r = 0;
    if (__builtin_add_overflow(a, b, &r) || r == kMin) {
        return std::nullopt;
    }
    return r;
}

// The integer q-th root of n >= 0 when n is a perfect q-th power.
std::optional<std::int64_t> ExactRoot(std::int64_t n, std::int64_t q) {
    const auto guess = static_cast<std::int64_t>(
        std::llround(std::pow(static_cast<double>(n), 1.0 / static_cast<double>(q))));
    for (std::int64_t r = std::max<std::int64_t>(0, guess - 1); r <= guess + 1; ++r) {
        std::optional<std::int64_t> p = 1;
        for (std::int64_t i = 0; i < q && p; ++i) {
            p = CheckedMul(*p, r);
        }
        if (p && *p == n) {
            return r;
        }
    }
    return std::nullopt;
}

} // namespace

std::int64_t Gcd(std::int64_t a, std::int64_t b) {
    a = std::llabs(a);
    b = std::llabs(b);
    while (b != 0) {
        a = std::exchange(b, a % b);
    }
    return a;
}

Rational::Rational(std::int64_t num, std::int64_t den) {
    if (den == 0 || num == kMin || den == kMin) {
        throw std::invalid_argument("Rational: zero or unrepresentable denominator");
    }
    const std::int64_t g = Gcd(num, den);
    num_ = (den < 0 ? -num : num) / (g == 0 ? 1 : g);
    den_ = std::llabs(den) / (g == 0 ? 1 : g);
}

double Rational::ToDouble() const {
    return static_cast<double>(num_) / static_cast<double>(den_);
}

std::string Rational::ToString() const {
    return den_ == 1 ? std::to_string(num_) : std::to_string(num_) + "/" + std::to_string(den_);
}

bool operator<(const Rational& a, const Rational& b) {
    // Cross-multiplication in long double would round; compare exactly through 128 bits.
    __extension__ using Wide = __int128;
    return static_cast<Wide>(a.num()) * b.den() < static_cast<Wide>(b.num()) * a.den();
}

std::optional<Rational> Add(const Rational& a, const Rational& b) {
    const std::int64_t g = Gcd(a.den(), b.den());
    const auto lhs = CheckedMul(a.num(), b.den() / g);
    const auto rhs = CheckedMul(b.num(), a.den() / g);
    const auto den = CheckedMul(a.den() / g, b.den());
    if (!lhs || !rhs || !den) {
        return std::nullopt;
    }
    const auto num = CheckedAdd(*lhs, *rhs);
    if (!num) {
        return std::nullopt;
    }
    return Rational(*num, *den);
}

Rational Negate(const Rational& a) {
    return Rational(-a.num(), a.den());
}

std::optional<Rational> Sub(const Rational& a, const Rational& b) {
    return Add(a, Negate(b));
}

std::optional<Rational> Mul(const Rational& a, const Rational& b) {
    // Cross-cancel first so that products of reduced fractions overflow only when they must.
    const std::int64_t g1 = Gcd(a.num(), b.den());
    const std::int64_t g2 = Gcd(b.num(), a.den());
    const auto num = CheckedMul(a.num() / (g1 == 0 ? 1 : g1), b.num() / (g2 == 0 ? 1 : g2));
    const auto den = CheckedMul(a.den() / (g2 == 0 ? 1 : g2), b.den() / (g1 == 0 ? 1 : g1));
    if (!num || !den) {
        return std::nullopt;
    }
    return Rational(*num, *den);
}

std::optional<Rational> Div(const Rational& a, const Rational& b) {
    if (b.IsZero()) {
        return std::nullopt;
    }
    return Mul(a, Rational(b.den(), b.num()));
}

std::optional<Rational> Pow(const Rational& base, const Rational& exponent) {
    if (exponent.IsZero()) {
        return Rational(1);
    }
    if (base.IsZero()) {
        return exponent.IsNegative() ? std::nullopt : std::optional<Rational>(Rational(0));
    }
    Rational b = base;
    if (!exponent.IsInteger()) {
        // A root of a negative number is not real (the language's pow follows C: NaN).
        if (base.IsNegative()) {
            return std::nullopt;
        }
        const auto num = ExactRoot(base.num(), exponent.den());
        const auto den = ExactRoot(base.den(), exponent.den());
        if (!num || !den) {
            return std::nullopt;
        }
        b = Rational(*num, *den);
    }
    std::int64_t n = std::llabs(exponent.num());
    if (n > 64) {
        return std::nullopt;
    }
    std::optional<Rational> result = Rational(1);
    for (; n > 0 && result; --n) {
        result = Mul(*result, b);
    }
    if (result && exponent.IsNegative()) {
        return Div(Rational(1), *result);
    }
    return result;
}

} // namespace aether::symbolic
