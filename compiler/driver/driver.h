// The aethc command line: parses arguments, dispatches to a subcommand, returns the exit code.
#pragma once

#include <iosfwd>
#include <string>

namespace aether::driver {

// The text of `aethc --version`: aethc's version and the LLVM it was built with.
std::string VersionText();

// Runs aethc as if from main(); results go to `out`, diagnostics and usage errors to `err`.
int RunDriver(int argc, const char* const* argv, std::ostream& out, std::ostream& err);

} // namespace aether::driver
