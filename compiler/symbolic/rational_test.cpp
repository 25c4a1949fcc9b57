#include "symbolic/rational.h"

#include <catch2/catch.hpp>

#include <limits>

using aether::symbolic::Rational;

TEST_CASE("rationals are kept in lowest terms with a positive denominator", "[symbolic]") {
    CHECK(Rational(6, -4) == Rational(-3, 2));
    CHECK(Rational(6, -4).ToString() == "-3/2");
    CHECK(Rational(0, 5) == Rational(0));
    CHECK(Rational(10, 5).IsInteger());
}

TEST_CASE("rational arithmetic is exact", "[symbolic]") {
    using aether::symbolic::Add;
    using aether::symbolic::Div;
    using aether::symbolic::Mul;
    CHECK(*Add(Rational(1, 3), Rational(1, 6)) == Rational(1, 2));
    CHECK(*Mul(Rational(2, 3), Rational(9, 4)) == Rational(3, 2));
    CHECK(*Div(Rational(1, 2), Rational(1, 4)) == Rational(2));
    CHECK_FALSE(Div(Rational(1), Rational(0)));
    CHECK(Rational(1, 3) < Rational(1, 2));
}

TEST_CASE("rational overflow is reported, not wrapped", "[symbolic]") {
    const Rational big(std::numeric_limits<std::int64_t>::max() / 2 + 1);
    CHECK_FALSE(aether::symbolic::Add(big, big));
    CHECK_FALSE(aether::symbolic::Mul(big, Rational(3)));
    CHECK(aether::symbolic::Mul(Rational(big.num(), 3), Rational(3, big.num()))->IsOne());
}

TEST_CASE("rational powers are exact or absent", "[symbolic]") {
    using aether::symbolic::Pow;
    CHECK(*Pow(Rational(4, 9), Rational(1, 2)) == Rational(2, 3));
    CHECK(*Pow(Rational(2, 3), Rational(-2)) == Rational(9, 4));
    CHECK(*Pow(Rational(8), Rational(2, 3)) == Rational(4));
    CHECK_FALSE(Pow(Rational(2), Rational(1, 2)));
    CHECK_FALSE(Pow(Rational(-4), Rational(1, 2)));
    CHECK_FALSE(Pow(Rational(0), Rational(-1)));
}
