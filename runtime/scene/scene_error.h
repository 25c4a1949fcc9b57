// The one exception type for errors in user-supplied scene input (XML, meshes, images):
// it carries the file and line that caused it, so that every message points at its cause.
#pragma once

#include <stdexcept>
#include <string>

namespace aether::rt {

// Where in a scene file something was written; line 0 when no line applies (a whole file).
struct SourceLocation {
    std::string file;
    int line = 0;

    // "file:line", or "file" when line is 0.
    std::string ToString() const;
};

class SceneError : public std::runtime_error {
public:
    SceneError(SourceLocation where, const std::string& message);

    const SourceLocation& Where() const { return where_; }
    // The message without the location prefix that what() carries.
    const std::string& Message() const { return message_; }

private:
    SourceLocation where_;
    std::string message_;
};

} // namespace aether::rt
