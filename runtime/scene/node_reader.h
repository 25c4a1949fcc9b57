// Typed, checked access to one SceneNode's parameters for the plugin that interprets it.
// Every read marks the parameter consumed; Finish() then reports whatever was not read, which
// is how a misspelt or unsupported parameter becomes an error with its line instead of being
// silently ignored. In scenes of the 0.5 dialect, a few parameters of Mitsuba 0.5 that have no
// meaning here are accepted with a warning.
#pragma once

#include "scene/scene_node.h"

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace aether::rt {

class NodeReader {
public:
    NodeReader(const SceneNode& node, std::vector<std::string>& warnings)
        : node_(node), warnings_(warnings) {}

    const SceneNode& Node() const { return node_; }
    bool Has(std::string_view name) const;

    int64_t Integer(std::string_view name, int64_t fallback);
    float Float(std::string_view name, float fallback); // an <integer> is accepted too
    std::optional<float> OptionalFloat(std::string_view name);
    bool Boolean(std::string_view name, bool fallback);
    std::string String(std::string_view name, std::string fallback);
    std::optional<std::string> OptionalString(std::string_view name);
    Vec3f Point(std::string_view name, Vec3f fallback);
    Rgb Color(std::string_view name, Rgb fallback); // <rgb>, <spectrum> or a <float> grey
    Transform TransformProperty(std::string_view name);
    // The property itself (consumed), or null; for parameters of several possible types.
    const Property* Take(std::string_view name);

    // A nested object or <ref> bound to `name` (consumed), or null.
    const ChildNode* TakeNamedChild(std::string_view name);
    // Unnamed nested objects and refs of `kind`, in document order (consumed).
    std::vector<const ChildNode*> TakeChildren(NodeKind kind);

    // Errors for every parameter and nested object that was not read.
    void Finish();

    [[noreturn]] void Fail(const std::string& message) const;
    [[noreturn]] void FailAt(const Property& p, const std::string& message) const;
    // At the parameter's line when it was given, else at the node's.
    [[noreturn]] void FailAtParameter(std::string_view name, const std::string& message) const;

private:
    const Property* Find(std::string_view name) const;
    [[noreturn]] void WrongType(const Property& p, const char* expected) const;

    void NoteQueried(std::string_view name) const;

    const SceneNode& node_;
    std::vector<std::string>& warnings_;
    // Every parameter name the plugin asked for, to say what it expects when one is unused.
    mutable std::vector<std::string> queried_;
};

} // namespace aether::rt
