// One aethc subcommand: its CLI11 definition and what running it does.
#pragma once

#include "driver/exit_code.h"

#include <functional>
#include <iosfwd>
#include <string_view>

namespace CLI {
class App;
}

namespace aether::driver {

struct Subcommand {
    CLI::App* app = nullptr;
    // Runs the command once its options are parsed; `out` gets results, `err` diagnostics.
    std::function<ExitCode(std::ostream& out, std::ostream& err)> run;
};

// Each Add*Command defines the subcommand's options on `aethc` and binds them to its run.
Subcommand AddCheckCommand(CLI::App& aethc);
Subcommand AddCompileCommand(CLI::App& aethc);
Subcommand AddExplainCommand(CLI::App& aethc);
Subcommand AddRenderCommand(CLI::App& aethc);
Subcommand AddLspCommand(CLI::App& aethc);

// The answer of a subcommand whose implementation has not landed yet.
ExitCode NotImplemented(std::string_view command, std::ostream& err);

} // namespace aether::driver
