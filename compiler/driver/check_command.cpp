#include "driver/command.h"

#include <CLI/CLI.hpp>

#include <memory>
#include <string>
#include <vector>

namespace aether::driver {

namespace {

struct CheckOptions {
    std::vector<std::string> files;
    std::vector<std::string> includeDirs;
    int errorLimit = 20;
    std::string diagnosticsFormat = "text";
    bool dumpAst = false;
};

} // namespace

Subcommand AddCheckCommand(CLI::App& aethc) {
    auto opts = std::make_shared<CheckOptions>();
    CLI::App* cmd =
        aethc.add_subcommand("check", "Parse and check .aeth files; report diagnostics");
    cmd->add_option("files", opts->files, ".aeth files to check")->required();
    cmd->add_option("-I", opts->includeDirs, "Add DIR to the module search path")->type_name("DIR");
    cmd->add_option("--error-limit", opts->errorLimit, "Stop after N errors (0: no limit)")
        ->check(CLI::NonNegativeNumber)
        ->capture_default_str();
    cmd->add_option("--diagnostics-format", opts->diagnosticsFormat, "Diagnostics as text or json")
        ->check(CLI::IsMember({"text", "json"}))
        ->capture_default_str();
    cmd->add_flag("--dump-ast", opts->dumpAst, "Print the checked syntax tree");
    return {cmd, [opts](std::ostream&, std::ostream& err) { return NotImplemented("check", err); }};
}

} // namespace aether::driver
