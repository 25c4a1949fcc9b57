// printf-style formatting of numbers (each passed as a double: "%.0f" for counts), for the
// messages of CheckResult.
#pragma once

#include <cstdio>
#include <string>

namespace aether::stats {

template <typename... Numbers>
std::string Format(const char* format, Numbers... numbers) {
    char buffer[512];
    std::snprintf(buffer, sizeof buffer, format, static_cast<double>(numbers)...);
    return buffer;
}

} // namespace aether::stats
