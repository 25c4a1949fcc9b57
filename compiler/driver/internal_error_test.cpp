#include "driver/internal_error.h"

#include <catch2/catch.hpp>

#include <sstream>
#include <stdexcept>

using aether::driver::RunGuarded;

TEST_CASE("an exception escaping a command is an internal error with exit code 3", "[driver]") {
    std::ostringstream err;
    const int code = RunGuarded([]() -> int { throw std::logic_error("broken invariant"); }, err);
    CHECK(code == 3);
    CHECK_THAT(err.str(),
               Catch::Matchers::StartsWith("aethc: internal compiler error: broken invariant\n"));
}

TEST_CASE("a command that returns normally keeps its exit code", "[driver]") {
    std::ostringstream err;
    CHECK(RunGuarded([] { return 1; }, err) == 1);
    CHECK(err.str().empty());
}
