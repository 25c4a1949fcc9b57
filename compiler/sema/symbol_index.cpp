#include "sema/symbol_index.h"

namespace aether::sema {

const SymbolReference* SymbolIndex::At(frontend::FileId file, uint32_t offset) const {
    const SymbolReference* best = nullptr;
    for (const SymbolReference& r : references_) {
        const frontend::SourceRange& u = r.use;
        if (u.begin.file != file || offset < u.begin.offset || offset > u.end) {
            continue;
        }
        // A cursor strictly inside a name beats one at the end of the name before it.
        const bool inside = offset < u.end;
        const bool bestInside = best && offset < best->use.end;
        if (!best || (inside && !bestInside)
            || (inside == bestInside
                && u.end - u.begin.offset < best->use.end - best->use.begin.offset)) {
            best = &r;
        }
    }
    return best;
}

} // namespace aether::sema
