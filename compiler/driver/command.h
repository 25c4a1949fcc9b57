// aethc's subcommands: the options each takes, as plain values, and what running it does.
// Only driver.cpp knows the command line that fills them (CLI11 is costly to compile, and the
// commands need none of it).
#pragma once

#include "driver/exit_code.h"

#include <cstdint>
#include <iosfwd>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace aether::driver {

// `out` gets a command's results, `err` its diagnostics.

struct CheckOptions {
    std::vector<std::string> files;
    std::vector<std::string> includeDirs;
    int errorLimit = 20;
    std::string diagnosticsFormat = "text";
    bool dumpAst = false;
    bool parseOnly = false;
};
ExitCode RunCheck(const CheckOptions& opts, std::ostream& out, std::ostream& err);

struct CompileOptions {
    std::vector<std::string> files;
    std::vector<std::string> includeDirs;
    std::string outputDir;
    std::string emit = "cpp";
    std::string precision = "f32";
    std::string cppNamespace;
    std::string depfile;
    int optLevel = 2;
    bool printPasses = false; // list the passes (lower/pipeline.h) instead of compiling
    std::string dumpAfter;    // print the IR after this pass to the output stream
};
ExitCode RunCompile(const CompileOptions& opts, std::ostream& out, std::ostream& err);

struct ExplainOptions {
    std::string file;
    std::vector<std::string> includeDirs;
    std::string strategy;
    std::string format = "text";
    bool trace = false; // also list the rules, patterns and matchers of each step
};
ExitCode RunExplain(const ExplainOptions& opts, std::ostream& out, std::ostream& err);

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
ExitCode RunRender(const RenderOptions& opts, std::ostream& err);

// What is wrong with a --resolution value ("WxH", e.g. 256x256), or nothing.
std::optional<std::string> ResolutionError(std::string_view value);

// What is wrong with an output image's name (its format, by extension, must be one that the
// renderer writes), or nothing: checked before anything is rendered.
std::optional<std::string> ImageFileError(const std::string& path);

struct LspOptions {
    std::vector<std::string> includeDirs;
};
// Serves on the process's own stdin and stdout; `err` is the server's log.
ExitCode RunLsp(const LspOptions& opts, std::ostream& err);

// The answer of a subcommand whose implementation has not landed yet.
ExitCode NotImplemented(std::string_view command, std::ostream& err);

} // namespace aether::driver
