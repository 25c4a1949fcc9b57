#include "lower/exact_literal.h"

#include <catch2/catch.hpp>

using aether::lower::ExactDecimal;
using aether::symbolic::Rational;

TEST_CASE("decimal literals become exact rationals", "[lower]") {
    CHECK(ExactDecimal("0.05") == Rational(1, 20));
    CHECK(ExactDecimal("42") == Rational(42));
    CHECK(ExactDecimal("2e-3") == Rational(1, 500));
    CHECK(ExactDecimal("1.5E+2") == Rational(150));
    CHECK(ExactDecimal("0.1") == Rational(1, 10)); // not the double nearest to 0.1
}

TEST_CASE("decimal literals beyond 64-bit rationals are refused", "[lower]") {
    CHECK_FALSE(ExactDecimal("1e40"));
    CHECK_FALSE(ExactDecimal("123456789012345678901234567890"));
}
