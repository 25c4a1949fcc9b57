#include "codegen/llvm/host_info.h"

#include <catch2/catch.hpp>

TEST_CASE("the LLVM host query reports LLVM 19 and a non-empty target", "[codegen][llvm]") {
    const auto host = aether::llvm_backend::QueryHost();
    CHECK_THAT(host.llvmVersion, Catch::Matchers::StartsWith("19."));
    CHECK_FALSE(host.triple.empty());
    CHECK_FALSE(host.cpu.empty());
}
