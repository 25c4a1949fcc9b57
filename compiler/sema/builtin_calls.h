// The types of calls of built-in functions and of the methods of built-in types: the
// overloads of docs/language.md (componentwise math on vectors, constructors, sampling
// primitives, paths and MIS). A call that matches no overload yields an explanation.
#pragma once

#include "sema/type.h"

#include <string>
#include <string_view>
#include <vector>

namespace aether::sema {

struct CallTyping {
    const Type* result = nullptr; // null when the call matches no overload
    std::string problem;          // why not, as a diagnostic message
};

// A call of the built-in function or type `name`. `generic` holds the names between < >.
CallTyping TypeBuiltinCall(std::string_view name, const std::vector<std::string>& generic,
                           const std::vector<const Type*>& arguments, TypeTable& types);

// `base.member(arguments)` for a base of a built-in type; nullopt result with an empty problem
// means the type has no such method.
CallTyping TypeMethodCall(const Type* base, std::string_view member,
                          const std::vector<const Type*>& arguments, TypeTable& types);

// `base.member` (a field); null when there is none.
const Type* TypeField(const Type* base, std::string_view member, TypeTable& types);

} // namespace aether::sema
