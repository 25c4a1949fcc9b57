#include "codegen/integrator/cpp_names.h"

#include "codegen/cpp/cpp_keywords.h"

#include <set>

namespace aether::codegen {

std::string CppName(const std::string& name) {
    // Names of the generated code.
    static const std::set<std::string> kReserved = {
        "params", "context", "state", "std", "aether", "Pixel", "Create", "Destroy", "Radiance"};
    return kReserved.count(name) || cpp::IsCppKeyword(name) ? name + "_" : name;
}

std::string FloatSpelling(const std::string& spelling) {
    std::string s = spelling;
    if (s.find_first_of(".eE") == std::string::npos) {
        s += ".0";
    } else if (s.back() == '.') {
        s += "0";
    }
    return s + "f";
}

} // namespace aether::codegen
