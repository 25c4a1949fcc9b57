// printf-style formatting of up to four numbers, for the messages of CheckResult.
#pragma once

#include <cstdio>
#include <string>

namespace aether::stats {

inline std::string Format(const char* format, double a, double b = 0, double c = 0, double d = 0) {
    char buffer[256];
    std::snprintf(buffer, sizeof buffer, format, a, b, c, d);
    return buffer;
}

} // namespace aether::stats
