#include "support/library_versions.h"

#include <catch2/catch.hpp>

TEST_CASE("runtime library versions name Embree 3, OpenImageIO and oneTBB", "[support]") {
    const std::string v = aether::rt::RuntimeLibraryVersions();
    CHECK_THAT(v, Catch::Matchers::StartsWith("Embree 3."));
    CHECK_THAT(v, Catch::Matchers::Contains(", OpenImageIO 2."));
    CHECK_THAT(v, Catch::Matchers::Contains(", oneTBB 20"));
}
