#include "codegen/integrator/integrator_emitter.h"
#include "driver/command.h"
#include "driver/module_search_path.h"
#include "driver/render_module.h"
#include "driver/terminal.h"
#include "frontend/diagnostic_printer.h"
#include "lower/pipeline.h"
#include "sema/check.h"
#include "sema/module_loader.h"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <optional>
#include <ostream>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace aether::driver {

namespace {

// A positive integer of at most six digits, without sign or leading zero.
bool IsDimension(std::string_view s) {
    return !s.empty() && s.size() <= 6 && s[0] != '0'
           && std::all_of(s.begin(), s.end(), [](char c) { return c >= '0' && c <= '9'; });
}

// The diagnostics reported since the last call, printed.
class DiagnosticsPrinter {
public:
    DiagnosticsPrinter(const frontend::SourceManager& sources,
                       const frontend::DiagnosticEngine& diags, std::ostream& err)
        : sources_(sources), diags_(diags), err_(err) {}

    void PrintNew() {
        const auto& all = diags_.Diagnostics();
        const std::vector<frontend::Diagnostic> fresh(all.begin() + long(printed_), all.end());
        frontend::PrintText(fresh, sources_, {UseColorOnStderr()}, err_);
        printed_ = all.size();
    }

private:
    const frontend::SourceManager& sources_;
    const frontend::DiagnosticEngine& diags_;
    std::ostream& err_;
    size_t printed_ = 0;
};

} // namespace

ExitCode RunRender(const RenderOptions& opts, std::ostream& err) {
    frontend::SourceManager sources;
    frontend::DiagnosticEngine diags;
    DiagnosticsPrinter printer(sources, diags, err);
    const sema::LoadOptions load{ModuleSearchPath(opts.includeDirs), {}, true, {}};
    const sema::Program program = sema::LoadProgram({opts.integrator}, load, sources, diags);
    const sema::Semantics semantics = sema::CheckProgram(program, diags);
    printer.PrintNew();
    if (diags.ErrorCount() > 0) {
        return ExitCode::UserError;
    }

    RenderRequest request;
    request.pluginSource = [&]() -> std::optional<std::string> {
        std::optional<lower::ir::Integrator> integrator =
            program.modules.empty() ? std::nullopt
                                    : lower::RunIntegratorPasses(program, *program.modules.front(),
                                                                 semantics, "", diags);
        printer.PrintNew();
        if (diags.ErrorCount() > 0) {
            return std::nullopt;
        }
        if (!integrator) {
            throw std::runtime_error("the integrator passes produced no IR and reported no "
                                     "error");
        }
        return codegen::EmitIntegratorPlugin(*integrator);
    };
    request.scene = opts.scene;
    request.outputs = opts.outputs;
    request.stderrOutputs = opts.stderrOutputs;
    request.spp = opts.spp;
    request.maxDepth = opts.maxDepth;
    request.seed = opts.seed;
    if (opts.resolution) {
        const size_t x = opts.resolution->find('x');
        request.width = std::stoi(opts.resolution->substr(0, x));
        request.height = std::stoi(opts.resolution->substr(x + 1));
    }
    request.threads = opts.threads.value_or(0);
    request.savePartial = opts.savePartial;
    request.fastTraversal = opts.fastTraversal;
    request.runtimeIncludeDir = RuntimeIncludeDir();
    return static_cast<ExitCode>(LoadRenderModule()(request, err));
}

std::optional<std::string> ResolutionError(std::string_view value) {
    const size_t x = value.find('x');
    if (x != std::string_view::npos && IsDimension(value.substr(0, x))
        && IsDimension(value.substr(x + 1))) {
        return std::nullopt;
    }
    return "expected WIDTHxHEIGHT, e.g. 256x256";
}

std::optional<std::string> ImageFileError(const std::string& path) {
    std::string ext = std::filesystem::path(path).extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    if (ext == ".exr" || ext == ".png" || ext == ".pfm" || ext == ".hdr") {
        return std::nullopt;
    }
    return "'" + path + "': expected an image file ending in .exr, .png, .pfm or .hdr";
}

} // namespace aether::driver
