#include "lower/exact_literal.h"

#include <cstdint>
#include <cstdlib>
#include <string>

namespace aether::lower {

namespace {

// 10^n as a Rational factor, if it fits.
std::optional<symbolic::Rational> PowerOfTen(int n) {
    symbolic::Rational result(1);
    const symbolic::Rational ten(10);
    for (int i = 0; i < std::abs(n); ++i) {
        auto next = n > 0 ? symbolic::Mul(result, ten) : symbolic::Div(result, ten);
        if (!next) {
            return std::nullopt;
        }
        result = *next;
    }
    return result;
}

} // namespace

std::optional<symbolic::Rational> ExactDecimal(std::string_view spelling) {
    std::int64_t digits = 0;
    int exponent = 0;
    size_t i = 0;
    bool fraction = false;
    for (; i < spelling.size(); ++i) {
        const char c = spelling[i];
        if (c == '.') {
            fraction = true;
            continue;
        }
        if (c < '0' || c > '9') {
            break;
        }
        if (digits > (INT64_MAX - 9) / 10) {
            return std::nullopt;
        }
        digits = digits * 10 + (c - '0');
        exponent -= fraction ? 1 : 0;
    }
    if (i < spelling.size() && (spelling[i] == 'e' || spelling[i] == 'E')) {
        const int e = std::atoi(std::string(spelling.substr(i + 1)).c_str());
        if (e > 60 || e < -60) {
            return std::nullopt;
        }
        exponent += e;
    }
    const auto scale = PowerOfTen(exponent);
    if (!scale) {
        return std::nullopt;
    }
    return symbolic::Mul(symbolic::Rational(digits), *scale);
}

} // namespace aether::lower
