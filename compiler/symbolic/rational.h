// Exact rational literals. Every literal of the expression DAG is a Rational, so that constant
// folding never rounds; an operation whose result does not fit in 64-bit numerator/denominator
// reports std::nullopt and the simplifier then leaves the expression unfolded.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

namespace aether::symbolic {

class Rational {
public:
    constexpr Rational() = default;
    constexpr Rational(std::int64_t integer) : num_(integer) {}
    // Reduces to lowest terms with a positive denominator; den must not be 0.
    Rational(std::int64_t num, std::int64_t den);

    std::int64_t num() const { return num_; }
    std::int64_t den() const { return den_; }
    bool IsInteger() const { return den_ == 1; }
    bool IsZero() const { return num_ == 0; }
    bool IsOne() const { return num_ == 1 && den_ == 1; }
    bool IsNegative() const { return num_ < 0; }
    int Sign() const { return (num_ > 0) - (num_ < 0); }
    double ToDouble() const;
    std::string ToString() const; // "3", "-1/2"

    friend bool operator==(const Rational&, const Rational&) = default;
    friend bool operator<(const Rational& a, const Rational& b);

private:
    std::int64_t num_ = 0;
    std::int64_t den_ = 1;
};

std::optional<Rational> Add(const Rational& a, const Rational& b);
std::optional<Rational> Sub(const Rational& a, const Rational& b);
std::optional<Rational> Mul(const Rational& a, const Rational& b);
std::optional<Rational> Div(const Rational& a, const Rational& b); // nullopt for b = 0 too
Rational Negate(const Rational& a);                                // exact: |num| < 2^63
// base^exponent when the result is rational (integer powers, exact roots of perfect powers).
std::optional<Rational> Pow(const Rational& base, const Rational& exponent);
std::int64_t Gcd(std::int64_t a, std::int64_t b);

} // namespace aether::symbolic
