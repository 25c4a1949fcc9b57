// How names and literals of the language are written in generated integrator C++.
#pragma once

#include <string>

namespace aether::codegen {

// A language identifier as a C++ one: unchanged unless it is a C++ keyword or one of the
// names the generated code itself uses (params, context), which get a trailing underscore.
std::string CppName(const std::string& name);

// A float literal as written ("0.5", "1e-3", "2.") as a C++ float literal.
std::string FloatSpelling(const std::string& spelling);

} // namespace aether::codegen
