#include "scene/scene_error.h"

namespace aether::rt {

std::string SourceLocation::ToString() const {
    return line > 0 ? file + ":" + std::to_string(line) : file;
}

SceneError::SceneError(SourceLocation where, const std::string& message)
    : std::runtime_error(where.ToString() + ": error: " + message), where_(std::move(where)),
      message_(message) {}

} // namespace aether::rt
