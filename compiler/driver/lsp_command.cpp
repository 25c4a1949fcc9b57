#include "driver/command.h"
#include "driver/lsp/server.h"

#include <CLI/CLI.hpp>

#include <iostream>
#include <memory>
#include <string>
#include <vector>

namespace aether::driver {

namespace {

struct LspOptions {
    std::vector<std::string> includeDirs;
};

} // namespace

Subcommand AddLspCommand(CLI::App& aethc) {
    auto opts = std::make_shared<LspOptions>();
    CLI::App* cmd = aethc.add_subcommand(
        "lsp", "Run the Aether language server (Language Server Protocol over stdin/stdout)");
    cmd->add_option("-I", opts->includeDirs,
                    "Search DIR for imported modules (before the workspace folders and the "
                    "standard library)")
        ->type_name("DIR");
    return {cmd, [opts](std::ostream&, std::ostream& err) {
                // The protocol is on the process's own stdin and stdout; `err` is its log.
                std::ios::sync_with_stdio(false);
                lsp::Server server(opts->includeDirs, err);
                return server.Run(std::cin, std::cout) == 0 ? ExitCode::Success
                                                            : ExitCode::UserError;
            }};
}

} // namespace aether::driver
