// Literals of the source as exact rationals: the symbolic engine never rounds, so 0.05 must
// reach it as 1/20, not as the nearest double.
#pragma once

#include "symbolic/rational.h"

#include <optional>
#include <string_view>

namespace aether::lower {

// The exact value of a decimal literal ("0.05", "2e-3", "1.5E+2", "42"), or nullopt when it
// does not fit a 64-bit numerator and denominator.
std::optional<symbolic::Rational> ExactDecimal(std::string_view spelling);

} // namespace aether::lower
