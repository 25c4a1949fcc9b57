// Process exit codes of aethc: part of the command-line contract (docs/cli.md).
#pragma once

namespace aether::driver {

enum class ExitCode : int {
    Success = 0,       // the command did what was asked; warnings may have been printed
    UserError = 1,     // the input is wrong: diagnostics say where and why
    Usage = 2,         // the command line is wrong (unknown flag, bad value, missing argument)
    InternalError = 3, // a bug in aethc, reported on its own channel
    Interrupted = 130, // stopped by SIGINT (128 + 2, as a shell reports it)
};

constexpr int ToInt(ExitCode code) {
    return static_cast<int>(code);
}

} // namespace aether::driver
