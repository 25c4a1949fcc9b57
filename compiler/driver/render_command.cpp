#include "codegen/integrator/integrator_emitter.h"
#include "driver/command.h"
#include "driver/module_search_path.h"
#include "driver/render_module.h"
#include "driver/terminal.h"
#include "frontend/diagnostic_printer.h"
#include "sema/check.h"
#include "sema/module_loader.h"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <memory>
#include <optional>
#include <ostream>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace aether::driver {

namespace {

struct RenderOptions {
    std::string integrator;
    std::vector<std::string> includeDirs;
    std::string scene;
    std::vector<std::string> outputs;
    std::vector<std::string> stderrOutputs;
    // Unset options fall back to the scene's own settings (sampler, integrator, film).
    std::optional<int> spp;
    std::optional<int> maxDepth;
    std::optional<int> threads;
    std::optional<std::string> resolution;
    std::optional<uint64_t> seed;
    bool savePartial = false;
    bool fastTraversal = false;
};

// A positive integer of at most six digits, without sign or leading zero.
bool IsDimension(std::string_view s) {
    return !s.empty() && s.size() <= 6 && s[0] != '0'
           && std::all_of(s.begin(), s.end(), [](char c) { return c >= '0' && c <= '9'; });
}

// "WxH", e.g. 128x128.
const CLI::Validator kResolution(
    [](std::string& value) -> std::string {
        const size_t x = value.find('x');
        const bool ok = x != std::string::npos && IsDimension(std::string_view(value).substr(0, x))
                        && IsDimension(std::string_view(value).substr(x + 1));
        return ok ? "" : "expected WIDTHxHEIGHT, e.g. 256x256";
    },
    "WxH");

// The formats WriteImage writes, by extension: checked before anything is rendered.
const CLI::Validator kImageFile(
    [](std::string& value) -> std::string {
        std::string ext = std::filesystem::path(value).extension().string();
        std::transform(ext.begin(), ext.end(), ext.begin(),
                       [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
        const bool ok = ext == ".exr" || ext == ".png" || ext == ".pfm" || ext == ".hdr";
        return ok ? ""
                  : "'" + value + "': expected an image file ending in .exr, .png, .pfm or .hdr";
    },
    "");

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

ExitCode RunRender(const RenderOptions& opts, std::ostream& err) {
    frontend::SourceManager sources;
    frontend::DiagnosticEngine diags;
    DiagnosticsPrinter printer(sources, diags, err);
    const sema::LoadOptions load{ModuleSearchPath(opts.includeDirs), {}, true, {}};
    const sema::Program program = sema::LoadProgram({opts.integrator}, load, sources, diags);
    sema::CheckProgram(program, diags);
    printer.PrintNew();
    if (diags.ErrorCount() > 0) {
        return ExitCode::UserError;
    }

    RenderRequest request;
    request.pluginSource = [&]() -> std::optional<std::string> {
        std::optional<std::string> source = codegen::EmitIntegratorPlugin(program, "", diags);
        printer.PrintNew();
        if (diags.ErrorCount() > 0) {
            return std::nullopt;
        }
        if (!source) {
            throw std::runtime_error("the integrator backend generated no code and reported no "
                                     "error");
        }
        return source;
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

} // namespace

Subcommand AddRenderCommand(CLI::App& aethc) {
    auto opts = std::make_shared<RenderOptions>();
    CLI::App* cmd = aethc.add_subcommand("render", "Render a Mitsuba scene with an integrator");
    cmd->add_option("integrator", opts->integrator, "Integrator module (.aeth)")->required();
    cmd->add_option("--scene", opts->scene, "Mitsuba scene (.xml)")->required()->type_name("FILE");
    cmd->add_option("-o", opts->outputs,
                    "Output image (.exr, .png, .pfm or .hdr); repeat -o for several formats")
        ->required()
        ->allow_extra_args(false) // `-o a.png b.aeth`: b.aeth is the integrator
        ->check(kImageFile)
        ->type_name("IMAGE");
    cmd->add_option("--stderr-image", opts->stderrOutputs,
                    "Also write each pixel's standard error (of the mean of its samples) to IMAGE")
        ->allow_extra_args(false)
        ->check(kImageFile)
        ->type_name("IMAGE");
    cmd->add_option("-I", opts->includeDirs, "Add DIR to the module search path")->type_name("DIR");
    cmd->add_option("--spp", opts->spp, "Samples per pixel (default: the scene's sampler)")
        ->check(CLI::PositiveNumber);
    cmd->add_option("--max-depth", opts->maxDepth,
                    "Longest path, in Mitsuba's convention (-1: unlimited; default: the scene's)")
        ->check(CLI::Range(-1, 1 << 16));
    cmd->add_option("--seed", opts->seed, "Seed of the sample sequence (default: the scene's)");
    cmd->add_option("--threads", opts->threads, "Worker threads (default: all cores)")
        ->check(CLI::PositiveNumber);
    cmd->add_option("--resolution", opts->resolution, "Override the film size")->check(kResolution);
    cmd->add_flag("--save-partial", opts->savePartial,
                  "On Ctrl-C (SIGINT), write the image rendered so far");
    cmd->add_flag("--fast-traversal", opts->fastTraversal,
                  "Embree's fast ray traversal, as Mitsuba 3 uses (default: the robust one, "
                  "watertight at edges that triangles share)");
    return {cmd, [opts](std::ostream&, std::ostream& err) { return RunRender(*opts, err); }};
}

} // namespace aether::driver
