// Running a program (the system C++ compiler) without a shell, so that file names with spaces
// or quotes need no escaping, and collecting what it prints.
#pragma once

#include <string>
#include <vector>

namespace aether::driver {

struct CommandResult {
    bool started = false; // false: the program could not be run at all (see `output`)
    int exitStatus = -1;  // the exit status, or 128 + the signal that ended it
    std::string output;   // stdout and stderr, interleaved as written
};

// argv[0] is looked up on PATH.
CommandResult RunCommand(const std::vector<std::string>& argv);

} // namespace aether::driver
