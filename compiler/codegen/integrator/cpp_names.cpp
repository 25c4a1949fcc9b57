#include "codegen/integrator/cpp_names.h"

#include <set>

namespace aether::codegen {

std::string CppName(const std::string& name) {
    static const std::set<std::string> kReserved = {
        "alignas", "alignof", "and", "asm", "auto", "bitand", "bitor", "bool", "case", "catch",
        "char", "class", "compl", "concept", "const", "consteval", "constexpr", "constinit",
        "const_cast", "continue", "co_await", "co_return", "co_yield", "decltype", "default",
        "delete", "do", "double", "dynamic_cast", "else", "enum", "explicit", "export", "extern",
        "false", "float", "for", "friend", "goto", "if", "inline", "int", "long", "mutable",
        "namespace", "new", "noexcept", "not", "nullptr", "operator", "or", "private", "protected",
        "public", "register", "reinterpret_cast", "requires", "return", "short", "signed", "sizeof",
        "static", "static_assert", "static_cast", "struct", "switch", "template", "this", "throw",
        "true", "try", "typedef", "typeid", "typename", "union", "unsigned", "using", "virtual",
        "void", "volatile", "wchar_t", "while", "xor",
        // Names of the generated code.
        "params", "context", "state", "std", "aether", "Pixel", "Create", "Destroy", "Radiance"};
    return kReserved.count(name) ? name + "_" : name;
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
