#include "support/library_versions.h"

#include <OpenImageIO/imageio.h>
#include <embree3/rtcore_config.h>
#include <oneapi/tbb/version.h>

namespace aether::rt {

std::string RuntimeLibraryVersions() {
    // OpenImageIO encodes its version as 10000 * major + 100 * minor + patch.
    const int oiio = OIIO::openimageio_version();
    return std::string("Embree ") + RTC_VERSION_STRING + ", OpenImageIO "
           + std::to_string(oiio / 10000) + "." + std::to_string(oiio / 100 % 100) + "."
           + std::to_string(oiio % 100) + ", oneTBB " + TBB_runtime_version();
}

} // namespace aether::rt
