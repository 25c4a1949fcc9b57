#include "driver/command.h"

#include <CLI/CLI.hpp>

#include <memory>
#include <string>
#include <vector>

namespace aether::driver {

namespace {

struct CompileOptions {
    std::vector<std::string> files;
    std::vector<std::string> includeDirs;
    std::string outputDir;
    std::string emit = "cpp";
    std::string precision = "f32";
    int optLevel = 2;
};

} // namespace

Subcommand AddCompileCommand(CLI::App& aethc) {
    auto opts = std::make_shared<CompileOptions>();
    CLI::App* cmd = aethc.add_subcommand("compile", "Compile .aeth modules to C++ or LLVM IR");
    cmd->add_option("files", opts->files, ".aeth modules to compile")->required();
    cmd->add_option("-o", opts->outputDir, "Directory for the generated files")
        ->required()
        ->type_name("DIR");
    cmd->add_option("-I", opts->includeDirs, "Add DIR to the module search path")->type_name("DIR");
    cmd->add_option("--emit", opts->emit, "What to generate")
        ->check(CLI::IsMember({"cpp", "llvm"}))
        ->capture_default_str();
    cmd->add_option("--precision", opts->precision, "Floating-point precision of generated code")
        ->check(CLI::IsMember({"f32", "f64"}))
        ->capture_default_str();
    cmd->add_option("-O", opts->optLevel, "Optimization level (-O0, -O1, -O2)")
        ->check(CLI::Range(0, 2))
        ->capture_default_str();
    return {cmd,
            [opts](std::ostream&, std::ostream& err) { return NotImplemented("compile", err); }};
}

} // namespace aether::driver
