// The C++20 keywords, which generated C++ cannot use as names: both C++ back ends (strategies
// and integrators) rename language identifiers that are keywords.
#pragma once

#include <string_view>

namespace aether::codegen::cpp {

bool IsCppKeyword(std::string_view name);

} // namespace aether::codegen::cpp
