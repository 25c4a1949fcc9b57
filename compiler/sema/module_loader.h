// Loading a program: the root files given on the command line and, transitively, every module
// they import, found on the search path. `import a.b.c;` names the file a/b/c.aeth in the
// first search directory that has it. Missing modules and import cycles are diagnosed.
#pragma once

#include "frontend/ast.h"
#include "frontend/diagnostics.h"
#include "frontend/parser.h"
#include "frontend/source_manager.h"
#include "frontend/token.h"

#include <map>
#include <memory>
#include <string>
#include <vector>

namespace aether::sema {

struct LoadedModule {
    std::string name; // dotted module path, or the file name for a root file
    const frontend::SourceFile* file = nullptr;
    std::vector<frontend::Token> tokens; // the syntax tree's strings point into the file
    frontend::Module ast;
    // One entry per ast.imports: the imported module, or null if it could not be loaded.
    std::vector<const LoadedModule*> imports;
};

struct Program {
    std::vector<std::unique_ptr<LoadedModule>> modules; // roots first, in command-line order
    size_t rootCount = 0;
};

struct LoadOptions {
    std::vector<std::string> searchPath; // -I directories, then the standard library's
    frontend::ParserLimits limits;
    bool followImports = true; // false: parse the root files only
    // Texts that replace files on disk, by canonical path (an editor's unsaved documents).
    std::map<std::string, std::string> overlays;
};

Program LoadProgram(const std::vector<std::string>& roots, const LoadOptions& options,
                    frontend::SourceManager& sources, frontend::DiagnosticEngine& diags);

// A program of one module held in memory (tests, fuzzing, benchmarks); imports are not
// followed, so they resolve to nothing.
Program LoadSource(std::string name, std::string text, frontend::SourceManager& sources,
                   frontend::DiagnosticEngine& diags);

} // namespace aether::sema
