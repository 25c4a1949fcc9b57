// Catch2 wrappers over CheckResult: the result's line is printed (the evidence of every run,
// visible in `ctest -V`) and attached to the assertion.
#pragma once

#include "check_result.h"

#include <catch2/catch.hpp>

#include <cstdio>

namespace aether::stats {

inline void Report(const CheckResult& result) {
    std::printf("%s\n", result.Describe().c_str());
}

} // namespace aether::stats

#define AETHER_REQUIRE_PASSES(expr)                                                                \
    do {                                                                                           \
        const ::aether::stats::CheckResult aether_result_ = (expr);                                \
        ::aether::stats::Report(aether_result_);                                                   \
        INFO(aether_result_.Describe());                                                           \
        REQUIRE(aether_result_.passed);                                                            \
    } while (false)

#define AETHER_REQUIRE_REJECTS(expr)                                                               \
    do {                                                                                           \
        const ::aether::stats::CheckResult aether_result_ = (expr);                                \
        ::aether::stats::Report(aether_result_);                                                   \
        INFO(aether_result_.Describe());                                                           \
        REQUIRE_FALSE(aether_result_.passed);                                                      \
    } while (false)

// The non-fatal form, for running every check of a strategy and seeing every failure.
#define AETHER_CHECK_PASSES(expr)                                                                  \
    do {                                                                                           \
        const ::aether::stats::CheckResult aether_result_ = (expr);                                \
        ::aether::stats::Report(aether_result_);                                                   \
        INFO(aether_result_.Describe());                                                           \
        CHECK(aether_result_.passed);                                                              \
    } while (false)
