// One open document, checked as `aethc check` checks a file (its imports from the search
// path, or from other open documents), and the answers the server gives about it: diagnostics,
// hover, definition and its symbols. Rebuilt whenever the document or another open one
// changes; answers are positions in the client's encoding.
#pragma once

#include "driver/lsp/json_value.h"
#include "driver/lsp/positions.h"
#include "frontend/diagnostics.h"
#include "frontend/source_manager.h"
#include "sema/module_loader.h"
#include "sema/semantics.h"
#include "sema/symbol_index.h"

#include <map>
#include <string>
#include <vector>

namespace aether::driver::lsp {

struct AnalysisOptions {
    std::vector<std::string> searchPath;
    std::map<std::string, std::string> overlays; // open documents, by canonical path
    uint32_t errorLimit = 20;                    // as aethc check's --error-limit
    PositionEncoding encoding = PositionEncoding::Utf16;
};

class DocumentAnalysis {
public:
    DocumentAnalysis(const std::string& path, const AnalysisOptions& options);

    // The document's diagnostics as LSP Diagnostic objects; problems of the modules it imports
    // are reported at the import that brings them.
    Json Diagnostics() const;

    // Hover at a byte offset: the name's kind and type, its doc comment, and for a strategy
    // what aethc explain derives (measure, density, inverse); null where nothing is named.
    Json Hover(uint32_t offset) const;

    // The declaration of the name at `offset` (or the module an import names), as an LSP
    // Location; null for built-ins and where nothing is named.
    Json Definition(uint32_t offset) const;

    // The document's items as DocumentSymbol objects, with struct fields and integrator
    // functions as their children.
    Json Symbols() const;

    // The document's own file, or null when it could not be read.
    const frontend::SourceFile* File() const { return file_; }

private:
    Json Location(frontend::SourceRange range) const;
    std::string DerivedDensity(const frontend::Item& item) const;
    const sema::LoadedModule* OwnerOf(const frontend::Item& item) const;

    AnalysisOptions options_;
    frontend::SourceManager sources_;
    frontend::DiagnosticEngine diags_;
    sema::Program program_;
    sema::SymbolIndex index_;
    sema::Semantics semantics_;
    const frontend::SourceFile* file_ = nullptr;
};

} // namespace aether::driver::lsp
