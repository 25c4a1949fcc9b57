#include "driver/command.h"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace aether::driver {

namespace {

struct RenderOptions {
    std::string integrator;
    std::vector<std::string> includeDirs;
    std::string scene;
    std::string output;
    // Unset options fall back to the scene's own settings (sampler, integrator, film).
    std::optional<int> spp;
    std::optional<int> maxDepth;
    std::optional<int> threads;
    std::optional<std::string> resolution;
    unsigned seed = 0;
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

} // namespace

Subcommand AddRenderCommand(CLI::App& aethc) {
    auto opts = std::make_shared<RenderOptions>();
    CLI::App* cmd = aethc.add_subcommand("render", "Render a Mitsuba scene with an integrator");
    cmd->add_option("integrator", opts->integrator, "Integrator module (.aeth)")->required();
    cmd->add_option("--scene", opts->scene, "Mitsuba scene (.xml)")->required()->type_name("FILE");
    cmd->add_option("-o", opts->output, "Output image (.exr, .png, .pfm or .hdr)")
        ->required()
        ->type_name("IMAGE");
    cmd->add_option("-I", opts->includeDirs, "Add DIR to the module search path")->type_name("DIR");
    cmd->add_option("--spp", opts->spp, "Samples per pixel (default: the scene's sampler)")
        ->check(CLI::PositiveNumber);
    cmd->add_option("--max-depth", opts->maxDepth,
                    "Longest path, in Mitsuba's convention (-1: unlimited; default: the scene's)")
        ->check(CLI::Range(-1, 1 << 16));
    cmd->add_option("--seed", opts->seed, "Seed of the sample sequence")->capture_default_str();
    cmd->add_option("--threads", opts->threads, "Worker threads (default: all cores)")
        ->check(CLI::PositiveNumber);
    cmd->add_option("--resolution", opts->resolution, "Override the film size")->check(kResolution);
    return {cmd,
            [opts](std::ostream&, std::ostream& err) { return NotImplemented("render", err); }};
}

} // namespace aether::driver
