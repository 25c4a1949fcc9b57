// Replacement of subexpressions: every occurrence of a key (matched by node identity, so
// anywhere in the DAG) becomes its value. Used to plug preimages into densities.
#pragma once

#include "symbolic/expr.h"

#include <unordered_map>

namespace aether::symbolic {

using Replacements = std::unordered_map<Expr, Expr>;

Expr Substitute(Expr e, const Replacements& replacements);

} // namespace aether::symbolic
