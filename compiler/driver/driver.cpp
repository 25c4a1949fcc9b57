#include "driver/driver.h"

#include "codegen/llvm/host_info.h"
#include "driver/command.h"

#include <aether/version.h>

#include <CLI/CLI.hpp>

#include <ostream>
#include <vector>

namespace aether::driver {

std::string VersionText() {
    const llvm_backend::HostInfo host = llvm_backend::QueryHost();
    return std::string("aethc ") + AETHER_VERSION_STRING + "\nLLVM " + host.llvmVersion
           + ", default target " + host.triple + ", host CPU " + host.cpu;
}

namespace {

int UsageError(std::string_view message, std::ostream& err) {
    err << "aethc: error: " << message << "\nRun 'aethc help' for usage.\n";
    return ToInt(ExitCode::Usage);
}

// `aethc help [COMMAND]`: the help of aethc itself or of one of its subcommands.
int PrintHelp(CLI::App& aethc, const std::vector<Subcommand>& commands, const std::string& topic,
              std::ostream& out, std::ostream& err) {
    // App::help() would describe the subcommand that was parsed, i.e. `help` itself.
    if (topic.empty()) {
        out << aethc.get_formatter()->make_help(&aethc, "aethc", CLI::AppFormatMode::Normal);
        return ToInt(ExitCode::Success);
    }
    for (const Subcommand& command : commands) {
        if (command.app->get_name() == topic) {
            out << command.app->help("aethc");
            return ToInt(ExitCode::Success);
        }
    }
    return UsageError("unknown command '" + topic + "'", err);
}

} // namespace

int RunDriver(int argc, const char* const* argv, std::ostream& out, std::ostream& err) {
    CLI::App aethc("aethc: the Aether compiler for Monte Carlo sampling programs", "aethc");
    aethc.set_version_flag("--version", VersionText(), "Print the version of aethc and exit");
    aethc.require_subcommand(0, 1);

    const std::vector<Subcommand> commands = {AddCheckCommand(aethc), AddCompileCommand(aethc),
                                              AddExplainCommand(aethc), AddRenderCommand(aethc),
                                              AddLspCommand(aethc)};
    std::string helpTopic;
    CLI::App* help = aethc.add_subcommand("help", "Show help for aethc or one of its commands");
    help->add_option("command", helpTopic, "Command to describe");

    try {
        aethc.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        // --help and --version arrive as "errors" whose exit code is 0.
        if (e.get_exit_code() == 0) {
            return aethc.exit(e, out, err);
        }
        return UsageError(e.what(), err);
    }

    if (help->parsed()) {
        return PrintHelp(aethc, commands, helpTopic, out, err);
    }
    for (const Subcommand& command : commands) {
        if (command.app->parsed()) {
            return ToInt(command.run(out, err));
        }
    }
    err << aethc.help();
    return UsageError("no command given", err);
}

} // namespace aether::driver
