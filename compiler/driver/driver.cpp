#include "driver/driver.h"

#include "codegen/llvm/host_info.h"
#include "driver/command.h"

#include <aether/version.h>

#include <CLI/CLI.hpp>

#include <functional>
#include <memory>
#include <ostream>
#include <string>
#include <vector>

namespace aether::driver {

std::string VersionText() {
    const llvm_backend::HostInfo host = llvm_backend::QueryHost();
    return std::string("aethc ") + AETHER_VERSION_STRING + "\nLLVM " + host.llvmVersion
           + ", default target " + host.triple + ", host CPU " + host.cpu;
}

namespace {

// One subcommand: its options on the command line and what running it does.
struct Subcommand {
    CLI::App* app = nullptr;
    std::function<ExitCode(std::ostream& out, std::ostream& err)> run;
};

// A CLI11 check from one of the commands' own (e.g. ImageFileError): empty when the value is
// good, else the problem.
template <typename Check>
CLI::Validator ValidatorOf(Check check, std::string description) {
    return CLI::Validator(
        [check](std::string& value) -> std::string { return check(value).value_or(""); },
        std::move(description));
}

Subcommand AddCheckCommand(CLI::App& aethc) {
    auto opts = std::make_shared<CheckOptions>();
    CLI::App* cmd =
        aethc.add_subcommand("check", "Parse and check .aeth files; report diagnostics");
    cmd->add_option("files", opts->files, ".aeth files to check")->required();
    cmd->add_option("-I", opts->includeDirs,
                    "Search DIR for imported modules (before the standard library)")
        ->type_name("DIR");
    cmd->add_option("--error-limit", opts->errorLimit, "Stop after N errors (0: no limit)")
        ->check(CLI::NonNegativeNumber)
        ->capture_default_str();
    cmd->add_option("--diagnostics-format", opts->diagnosticsFormat, "Diagnostics as text or json")
        ->check(CLI::IsMember({"text", "json"}))
        ->capture_default_str();
    cmd->add_flag("--dump-ast", opts->dumpAst, "Print the syntax tree of each file");
    cmd->add_flag("--parse-only", opts->parseOnly,
                  "Check the syntax only: no imports, names or semantic rules");
    return {cmd,
            [opts](std::ostream& out, std::ostream& err) { return RunCheck(*opts, out, err); }};
}

Subcommand AddCompileCommand(CLI::App& aethc) {
    auto opts = std::make_shared<CompileOptions>();
    CLI::App* cmd = aethc.add_subcommand("compile", "Compile .aeth modules to C++ or LLVM IR");
    cmd->add_option("files", opts->files, ".aeth modules to compile (required)");
    cmd->add_option("-o", opts->outputDir, "Directory for the generated files (required)")
        ->type_name("DIR");
    cmd->add_option("-I", opts->includeDirs, "Add DIR to the module search path")->type_name("DIR");
    cmd->add_option("--emit", opts->emit, "What to generate")
        ->check(CLI::IsMember({"cpp", "llvm"}))
        ->capture_default_str();
    cmd->add_option("--precision", opts->precision, "Floating-point precision of generated code")
        ->check(CLI::IsMember({"f32", "f64"}))
        ->capture_default_str();
    cmd->add_option("--namespace", opts->cppNamespace,
                    "C++ namespace of the generated code (default: aeth::<file name>)")
        ->type_name("NS");
    cmd->add_option("--depfile", opts->depfile,
                    "Also write the .aeth files the output depends on, in Makefile syntax")
        ->type_name("FILE");
    cmd->add_option("-O", opts->optLevel, "Optimization level (-O0, -O1, -O2)")
        ->check(CLI::Range(0, 2))
        ->capture_default_str();
    cmd->add_flag("--print-passes", opts->printPasses,
                  "List the compiler's passes, in order, and exit");
    cmd->add_option("--dump-after", opts->dumpAfter,
                    "Print the IR after PASS (see --print-passes) to standard output")
        ->type_name("PASS");
    return {cmd,
            [opts](std::ostream& out, std::ostream& err) { return RunCompile(*opts, out, err); }};
}

Subcommand AddExplainCommand(CLI::App& aethc) {
    auto opts = std::make_shared<ExplainOptions>();
    CLI::App* cmd = aethc.add_subcommand(
        "explain", "Show what aethc derives for a strategy: its inverse, Jacobian and density");
    cmd->add_option("file", opts->file, ".aeth module that defines the strategy")->required();
    cmd->add_option("--strategy", opts->strategy, "Name of the strategy to explain")
        ->required()
        ->type_name("NAME");
    cmd->add_option("-I", opts->includeDirs,
                    "Search DIR for imported modules (before the standard library)")
        ->type_name("DIR");
    cmd->add_option("--format", opts->format, "Output as text, latex or json")
        ->check(CLI::IsMember({"text", "latex", "json"}))
        ->capture_default_str();
    cmd->add_flag("--trace", opts->trace,
                  "Also list which simplifier rule, inverter pattern or density matcher produced "
                  "each step (text format)");
    return {cmd,
            [opts](std::ostream& out, std::ostream& err) { return RunExplain(*opts, out, err); }};
}

Subcommand AddRenderCommand(CLI::App& aethc) {
    auto opts = std::make_shared<RenderOptions>();
    const CLI::Validator imageFile = ValidatorOf(ImageFileError, "");
    CLI::App* cmd = aethc.add_subcommand("render", "Render a Mitsuba scene with an integrator");
    cmd->add_option("integrator", opts->integrator, "Integrator module (.aeth)")->required();
    cmd->add_option("--scene", opts->scene, "Mitsuba scene (.xml)")->required()->type_name("FILE");
    cmd->add_option("-o", opts->outputs,
                    "Output image (.exr, .png, .pfm or .hdr); repeat -o for several formats")
        ->required()
        ->allow_extra_args(false) // `-o a.png b.aeth`: b.aeth is the integrator
        ->check(imageFile)
        ->type_name("IMAGE");
    cmd->add_option("--stderr-image", opts->stderrOutputs,
                    "Also write each pixel's standard error (of the mean of its samples) to IMAGE")
        ->allow_extra_args(false)
        ->check(imageFile)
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
    cmd->add_option("--resolution", opts->resolution, "Override the film size")
        ->check(ValidatorOf(ResolutionError, "WxH"));
    cmd->add_flag("--save-partial", opts->savePartial,
                  "On Ctrl-C (SIGINT), write the image rendered so far");
    cmd->add_flag("--fast-traversal", opts->fastTraversal,
                  "Embree's fast ray traversal, as Mitsuba 3 uses (default: the robust one, "
                  "watertight at edges that triangles share)");
    return {cmd, [opts](std::ostream&, std::ostream& err) { return RunRender(*opts, err); }};
}

Subcommand AddLspCommand(CLI::App& aethc) {
    auto opts = std::make_shared<LspOptions>();
    CLI::App* cmd = aethc.add_subcommand(
        "lsp", "Run the Aether language server (Language Server Protocol over stdin/stdout)");
    cmd->add_option("-I", opts->includeDirs,
                    "Search DIR for imported modules (before the workspace folders and the "
                    "standard library)")
        ->type_name("DIR");
    return {cmd, [opts](std::ostream&, std::ostream& err) { return RunLsp(*opts, err); }};
}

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
