#include "driver/command.h"

#include <ostream>

namespace aether::driver {

ExitCode NotImplemented(std::string_view command, std::ostream& err) {
    err << "aethc " << command << ": not implemented yet\n";
    return ExitCode::Usage;
}

} // namespace aether::driver
