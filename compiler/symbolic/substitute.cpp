#include "symbolic/substitute.h"

#include "symbolic/mutator.h"

namespace aether::symbolic {
namespace {

class Substituter : public Mutator {
public:
    explicit Substituter(const Replacements& r) : replacements_(r) {}

protected:
    // Every hook first looks the node up; the generated defaults then recurse through
    // MutateOperands, which calls Mutate, which lands back here for each operand.
#define AETHER_NODE_KIND(name, arity)                                                              \
    Expr Visit##name(Expr e) override { return Lookup(e); }
#include "symbolic/node_kinds.def"
#undef AETHER_NODE_KIND

private:
    Expr Lookup(Expr e) {
        if (auto it = replacements_.find(e); it != replacements_.end()) {
            return it->second;
        }
        return MutateOperands(e);
    }

    const Replacements& replacements_;
};

} // namespace

Expr Substitute(Expr e, const Replacements& replacements) {
    if (replacements.empty()) {
        return e;
    }
    return Substituter(replacements).Mutate(e);
}

} // namespace aether::symbolic
