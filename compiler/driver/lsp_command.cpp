#include "driver/command.h"
#include "driver/lsp/server.h"

#include <iostream>

namespace aether::driver {

ExitCode RunLsp(const LspOptions& opts, std::ostream& err) {
    std::ios::sync_with_stdio(false);
    lsp::Server server(opts.includeDirs, err);
    return server.Run(std::cin, std::cout) == 0 ? ExitCode::Success : ExitCode::UserError;
}

} // namespace aether::driver
