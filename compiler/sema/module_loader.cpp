#include "sema/module_loader.h"

#include "frontend/lexer.h"
#include "frontend/source_reader.h"

#include <filesystem>
#include <map>

namespace aether::sema {

using namespace frontend;
namespace fs = std::filesystem;

namespace {

std::unique_ptr<LoadedModule> ParseModule(std::string name, const SourceFile& file,
                                          DiagnosticEngine& diags, ParserLimits limits) {
    auto module = std::make_unique<LoadedModule>();
    module->name = std::move(name);
    module->file = &file;
    module->tokens = Lex(file, diags);
    module->ast = frontend::Parse(file, module->tokens, diags, limits);
    return module;
}

std::string DottedName(const Import& import) {
    std::string name;
    for (const Identifier& part : import.path) {
        name += (name.empty() ? "" : ".") + part.name;
    }
    return name;
}

class Loader {
public:
    Loader(const LoadOptions& options, SourceManager& sources, DiagnosticEngine& diags)
        : options_(options), sources_(sources), diags_(diags) {}

    Program Run(const std::vector<std::string>& roots) {
        for (const std::string& root : roots) {
            if (diags_.LimitReached()) {
                break;
            }
            if (const SourceFile* file = Read(root)) {
                const LoadedModule& module = Parse(root, *file);
                std::error_code ec;
                byPath_.emplace(fs::weakly_canonical(root, ec).string(), &module);
            }
        }
        program_.rootCount = program_.modules.size();
        if (!options_.followImports) {
            return std::move(program_);
        }
        // Imports are resolved breadth-first; the modules list grows while it is walked.
        for (size_t i = 0; i < program_.modules.size() && !diags_.LimitReached(); ++i) {
            ResolveImports(*program_.modules[i]);
        }
        DetectCycles();
        return std::move(program_);
    }

private:
    const std::string* Overlay(const std::string& path) const {
        if (options_.overlays.empty()) {
            return nullptr;
        }
        std::error_code ec;
        const auto it = options_.overlays.find(fs::weakly_canonical(path, ec).string());
        return it == options_.overlays.end() ? nullptr : &it->second;
    }

    const SourceFile* Read(const std::string& path) {
        if (const std::string* text = Overlay(path)) {
            return &sources_.AddFile(path, *text);
        }
        return ReadSourceFile(path, sources_, diags_);
    }

    LoadedModule& Parse(std::string name, const SourceFile& file) {
        program_.modules.push_back(ParseModule(std::move(name), file, diags_, options_.limits));
        return *program_.modules.back();
    }

    void ResolveImports(LoadedModule& module) {
        for (const Import& import : module.ast.imports) {
            module.imports.push_back(Find(import));
        }
    }

    const LoadedModule* Find(const Import& import) {
        fs::path relative;
        for (const Identifier& part : import.path) {
            relative /= part.name;
        }
        relative += ".aeth";
        for (const std::string& dir : options_.searchPath) {
            const fs::path candidate = fs::path(dir) / relative;
            std::error_code ec;
            if (!fs::is_regular_file(candidate, ec) && !Overlay(candidate.string())) {
                continue;
            }
            const std::string key = fs::weakly_canonical(candidate, ec).string();
            if (auto it = byPath_.find(key); it != byPath_.end()) {
                return it->second;
            }
            const SourceFile* file = Read(candidate.string());
            if (!file) {
                return nullptr;
            }
            const LoadedModule* loaded = &Parse(DottedName(import), *file);
            byPath_.emplace(key, loaded);
            return loaded;
        }
        std::string searched;
        for (const std::string& dir : options_.searchPath) {
            searched += (searched.empty() ? "" : ", ") + dir;
        }
        diags_.Report(DiagnosticKind::ModuleNotFound, import.range,
                      "module '" + DottedName(import) + "' not found (looked for '"
                          + relative.string() + "' in: "
                          + (searched.empty() ? "no search directories" : searched) + ")");
        return nullptr;
    }

    // An import cycle makes the order of initialisation and of density derivation undefined.
    void DetectCycles() {
        std::map<const LoadedModule*, int> state; // 1: on the current path, 2: done
        std::vector<const LoadedModule*> stack;
        for (const auto& m : program_.modules) {
            Visit(m.get(), state, stack);
        }
    }

    void Visit(const LoadedModule* m, std::map<const LoadedModule*, int>& state,
               std::vector<const LoadedModule*>& stack) {
        if (state[m] != 0) {
            return;
        }
        state[m] = 1;
        stack.push_back(m);
        for (size_t i = 0; i < m->imports.size(); ++i) {
            const LoadedModule* next = m->imports[i];
            if (!next) {
                continue;
            }
            if (state[next] == 1) {
                std::string cycle;
                bool inCycle = false;
                for (const LoadedModule* s : stack) {
                    inCycle = inCycle || s == next;
                    if (inCycle) {
                        cycle += s->name + " -> ";
                    }
                }
                diags_.Report(DiagnosticKind::ImportCycle, m->ast.imports[i].range,
                              "import cycle: " + cycle + next->name);
            } else {
                Visit(next, state, stack);
            }
        }
        stack.pop_back();
        state[m] = 2;
    }

    const LoadOptions& options_;
    SourceManager& sources_;
    DiagnosticEngine& diags_;
    Program program_;
    std::map<std::string, const LoadedModule*> byPath_;
};

} // namespace

Program LoadProgram(const std::vector<std::string>& roots, const LoadOptions& options,
                    SourceManager& sources, DiagnosticEngine& diags) {
    return Loader(options, sources, diags).Run(roots);
}

Program LoadSource(std::string name, std::string text, SourceManager& sources,
                   DiagnosticEngine& diags) {
    const SourceFile& file = sources.AddFile(name, std::move(text));
    auto module = ParseModule(std::move(name), file, diags, {});
    module->imports.assign(module->ast.imports.size(), nullptr);
    Program program;
    program.modules.push_back(std::move(module));
    program.rootCount = 1;
    return program;
}

} // namespace aether::sema
