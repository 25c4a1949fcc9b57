#include "driver/internal_error.h"

#include "driver/exit_code.h"

#include <exception>
#include <ostream>

namespace aether::driver {

namespace {

int ReportInternalError(const char* what, std::ostream& err) {
    err << "aethc: internal compiler error: " << what << "\n"
        << "This is a bug in aethc, not in your program. Please report it together with the\n"
        << "command line and the input files that triggered it.\n";
    return ToInt(ExitCode::InternalError);
}

} // namespace

int RunGuarded(const std::function<int()>& body, std::ostream& err) {
    try {
        return body();
    } catch (const std::exception& e) {
        return ReportInternalError(e.what(), err);
    } catch (...) {
        return ReportInternalError("unknown exception", err);
    }
}

} // namespace aether::driver
