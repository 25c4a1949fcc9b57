#include "driver/command.h"

#include <CLI/CLI.hpp>

#include <memory>
#include <string>
#include <vector>

namespace aether::driver {

namespace {

struct ExplainOptions {
    std::string file;
    std::vector<std::string> includeDirs;
    std::string strategy;
    std::string format = "text";
};

} // namespace

Subcommand AddExplainCommand(CLI::App& aethc) {
    auto opts = std::make_shared<ExplainOptions>();
    CLI::App* cmd = aethc.add_subcommand(
        "explain", "Show what aethc derives for a strategy: its inverse, Jacobian and density");
    cmd->add_option("file", opts->file, ".aeth module that defines the strategy")->required();
    cmd->add_option("--strategy", opts->strategy, "Name of the strategy to explain")
        ->required()
        ->type_name("NAME");
    cmd->add_option("-I", opts->includeDirs, "Add DIR to the module search path")->type_name("DIR");
    cmd->add_option("--format", opts->format, "Output as text, latex or json")
        ->check(CLI::IsMember({"text", "latex", "json"}))
        ->capture_default_str();
    return {cmd,
            [opts](std::ostream&, std::ostream& err) { return NotImplemented("explain", err); }};
}

} // namespace aether::driver
