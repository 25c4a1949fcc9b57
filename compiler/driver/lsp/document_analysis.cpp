#include "driver/lsp/document_analysis.h"

#include "driver/explanation.h"
#include "driver/lsp/json_rpc.h"
#include "driver/lsp/uri.h"
#include "lower/strategy_derivation.h"
#include "sema/check.h"

#include <algorithm>
#include <sstream>
#include <unordered_map>

namespace aether::driver::lsp {

namespace {

using frontend::Severity;

// LSP's DiagnosticSeverity and SymbolKind numbers.
int SeverityNumber(Severity s) {
    return s == Severity::Error ? 1 : s == Severity::Warning ? 2 : 3;
}

enum LspSymbol {
    kMethod = 6,
    kField = 8,
    kFunction = 12,
    kConstant = 14,
    kStruct = 23,
    kClass = 5
};

const char* KeywordOf(const frontend::Item& item) {
    switch (item.kind) {
    case frontend::ItemKind::Strategy:
        return "strategy";
    case frontend::ItemKind::Integrator:
        return "integrator";
    case frontend::ItemKind::Mutation:
        return "mutation";
    case frontend::ItemKind::Function:
        return "fn";
    case frontend::ItemKind::Struct:
        return "struct";
    case frontend::ItemKind::Const:
        return "const";
    case frontend::ItemKind::Extern:
        return item.As<frontend::ExternItem>()->isStrategy ? "extern strategy" : "extern fn";
    }
    return "item";
}

int SymbolKindOf(const frontend::Item& item) {
    switch (item.kind) {
    case frontend::ItemKind::Struct:
        return kStruct;
    case frontend::ItemKind::Const:
        return kConstant;
    case frontend::ItemKind::Integrator:
        return kClass;
    default:
        return kFunction;
    }
}

std::string DocText(const std::string& doc) {
    return doc.empty() ? "" : "\n\n" + doc;
}

Json ToJson(Position p) {
    return {{"line", p.line}, {"character", p.character}};
}

Json RangeOf(const frontend::SourceFile& file, frontend::SourceRange range,
             PositionEncoding encoding) {
    return {{"start", ToJson(PositionOf(file, range.begin.offset, encoding))},
            {"end", ToJson(PositionOf(file, std::max(range.begin.offset, range.end), encoding))}};
}

} // namespace

DocumentAnalysis::DocumentAnalysis(const std::string& path, const AnalysisOptions& options)
    : options_(options), diags_(options.errorLimit) {
    const sema::LoadOptions load{options_.searchPath, {}, true, options_.overlays};
    program_ = sema::LoadProgram({path}, load, sources_, diags_);
    if (program_.rootCount > 0) {
        file_ = program_.modules.front()->file;
        semantics_ = sema::CheckProgram(program_, diags_, &index_);
    }
}

Json DocumentAnalysis::Location(frontend::SourceRange range) const {
    const frontend::SourceFile& file = sources_.File(range.begin.file);
    return {{"uri", UriFromPath(file.Name())}, {"range", RangeOf(file, range, options_.encoding)}};
}

Json DocumentAnalysis::Diagnostics() const {
    Json result = Json::array();
    if (!file_) {
        return result;
    }
    const sema::LoadedModule& root = *program_.modules.front();
    // Where a problem of another file shows in this one: the import of that file, else the
    // first import (it came in through one of them).
    auto placeInRoot = [&](frontend::FileId file) -> std::optional<frontend::SourceRange> {
        for (size_t i = 0; i < root.imports.size(); ++i) {
            if (root.imports[i] && root.imports[i]->file->Id() == file) {
                return root.ast.imports[i].range;
            }
        }
        if (!root.ast.imports.empty()) {
            return root.ast.imports.front().range;
        }
        return std::nullopt;
    };
    for (const frontend::Diagnostic& d : diags_.Diagnostics()) {
        Json diagnostic = {{"severity", SeverityNumber(d.severity)},
                           {"code", std::string(frontend::CodeOf(d.kind))},
                           {"source", "aethc"},
                           {"message", d.message}};
        if (!d.hasLocation) {
            diagnostic["range"] = RangeOf(*file_, {}, options_.encoding);
        } else if (d.range.begin.file == file_->Id()) {
            diagnostic["range"] = RangeOf(*file_, d.range, options_.encoding);
        } else {
            // Only errors of imported modules matter here; their warnings are theirs.
            const auto place = placeInRoot(d.range.begin.file);
            if (d.severity != Severity::Error || !place) {
                continue;
            }
            const frontend::SourceFile& other = sources_.File(d.range.begin.file);
            const auto at = other.Position(d.range.begin.offset);
            diagnostic["range"] = RangeOf(*file_, *place, options_.encoding);
            diagnostic["message"] = "in " + other.Name() + ":" + std::to_string(at.line) + ":"
                                    + std::to_string(at.column) + ": " + d.message;
        }
        Json related = Json::array();
        related.push_back({{"location", Location(d.range)}, {"message", d.message}});
        for (const frontend::DiagnosticNote& note : d.notes) {
            related.push_back({{"location", Location(note.range)}, {"message", note.message}});
        }
        if (d.hasLocation && (!d.notes.empty() || d.range.begin.file != file_->Id())) {
            diagnostic["relatedInformation"] = related;
        }
        result.push_back(std::move(diagnostic));
    }
    return result;
}

const sema::LoadedModule* DocumentAnalysis::OwnerOf(const frontend::Item& item) const {
    for (const auto& module : program_.modules) {
        for (const auto& candidate : module->ast.items) {
            if (candidate.get() == &item) {
                return module.get();
            }
        }
    }
    return nullptr;
}

// What explain shows of a strategy, or why it cannot be shown.
std::string DocumentAnalysis::DerivedDensity(const frontend::Item& item) const {
    const auto* strategy = item.As<frontend::StrategyItem>();
    const sema::LoadedModule* owner = OwnerOf(item);
    if (!strategy || !owner) {
        return "";
    }
    // Lowering expects a checked program.
    if (diags_.ErrorCount() > 0) {
        return "\n\nIts density is derived once the program has no errors.";
    }
    symbolic::Context ctx;
    lower::SourceMap map;
    frontend::DiagnosticEngine diags;
    const std::optional<lower::DerivedStrategy> derived =
        lower::DeriveStrategy(*strategy, *owner, semantics_, ctx, map, diags);
    if (!derived) {
        std::string reason = "its density cannot be derived";
        for (const frontend::Diagnostic& d : diags.Diagnostics()) {
            if (d.severity == Severity::Error) {
                reason += ": " + d.message + " [" + std::string(frontend::CodeOf(d.kind)) + "]";
                break;
            }
        }
        return "\n\n" + reason;
    }
    std::ostringstream text;
    WriteExplanation(*derived, StrategyLocation(*strategy, *owner->file), ExplanationFormat::Text,
                     text);
    return "\n\n```text\n" + text.str() + "```";
}

Json DocumentAnalysis::Hover(uint32_t offset) const {
    if (!file_) {
        return nullptr;
    }
    const sema::SymbolReference* r = index_.At(file_->Id(), offset);
    if (!r) {
        return nullptr;
    }
    std::string signature;
    std::string extra;
    switch (r->kind) {
    case sema::SymbolKind::Item:
        signature = std::string(KeywordOf(*r->item)) + " " + r->name;
        extra = DocText(r->item->doc) + DerivedDensity(*r->item);
        break;
    case sema::SymbolKind::Local:
        signature = r->name;
        break;
    case sema::SymbolKind::Field:
        signature = "field " + r->name;
        break;
    case sema::SymbolKind::Builtin:
        signature = "built-in " + r->name;
        break;
    case sema::SymbolKind::Module:
        signature = "module " + r->name;
        break;
    }
    if (!r->type.empty() && r->kind != sema::SymbolKind::Module) {
        signature += ": " + r->type;
    }
    return {
        {"contents", {{"kind", "markdown"}, {"value", "```aeth\n" + signature + "\n```" + extra}}},
        {"range", RangeOf(*file_, r->use, options_.encoding)}};
}

Json DocumentAnalysis::Definition(uint32_t offset) const {
    if (!file_) {
        return nullptr;
    }
    const sema::LoadedModule& root = *program_.modules.front();
    for (size_t i = 0; i < root.ast.imports.size(); ++i) {
        const frontend::SourceRange& range = root.ast.imports[i].range;
        const bool inPath = !root.ast.imports[i].path.empty()
                            && offset >= root.ast.imports[i].path.front().range.begin.offset
                            && offset <= root.ast.imports[i].path.back().range.end;
        if (range.begin.file == file_->Id() && inPath && i < root.imports.size()
            && root.imports[i]) {
            return Location(frontend::SourceRange::Point({root.imports[i]->file->Id(), 0}));
        }
    }
    const sema::SymbolReference* r = index_.At(file_->Id(), offset);
    if (!r || !r->declaration) {
        return nullptr;
    }
    return Location(*r->declaration);
}

Json DocumentAnalysis::Symbols() const {
    Json result = Json::array();
    if (!file_) {
        return result;
    }
    auto symbol = [&](const std::string& name, int kind, frontend::SourceRange range,
                      frontend::SourceRange selection, const std::string& detail) {
        // A selection range must lie inside the range (the parser recovers partial items).
        if (selection.begin.offset < range.begin.offset || selection.end > range.end) {
            range = selection;
        }
        return Json{{"name", name.empty() ? "?" : name},
                    {"kind", kind},
                    {"detail", detail},
                    {"range", RangeOf(*file_, range, options_.encoding)},
                    {"selectionRange", RangeOf(*file_, selection, options_.encoding)},
                    {"children", Json::array()}};
    };
    // The declared types, by where the name starts: one pass, not a search per symbol.
    std::unordered_map<uint32_t, std::string> declared;
    for (const sema::SymbolReference& r : index_.References()) {
        if (r.isDeclaration && r.use.begin.file == file_->Id()) {
            declared.emplace(r.use.begin.offset, r.type);
        }
    }
    auto typeAt = [&](frontend::SourceRange name) {
        const auto it = declared.find(name.begin.offset);
        return it == declared.end() ? std::string() : it->second;
    };
    for (const auto& item : program_.modules.front()->ast.items) {
        Json s = symbol(item->name.name, SymbolKindOf(*item), item->range, item->name.range,
                        typeAt(item->name.range));
        if (const auto* st = item->As<frontend::StructItem>()) {
            for (const frontend::Field& f : st->fields) {
                s["children"].push_back(
                    symbol(f.name.name, kField, f.name.range, f.name.range, typeAt(f.name.range)));
            }
        } else if (const auto* in = item->As<frontend::IntegratorItem>()) {
            for (const auto& fn : in->functions) {
                s["children"].push_back(symbol(fn->name.name, kMethod, fn->range, fn->name.range,
                                               typeAt(fn->name.range)));
            }
        }
        result.push_back(std::move(s));
    }
    return result;
}

} // namespace aether::driver::lsp
