// The generic tree a Mitsuba XML file parses into, before any plugin interprets it: objects
// (shape, bsdf, ...) with a type, typed properties and nested or referenced objects. Every
// property and child remembers where it was written and whether a plugin has consumed it, so
// that nothing in a scene file is silently ignored.
#pragma once

#include "math/rgb.h"
#include "math/transform.h"
#include "math/vector.h"
#include "scene/scene_error.h"

#include <cstdint>
#include <memory>
#include <string>
#include <variant>
#include <vector>

namespace aether::rt {

enum class NodeKind {
    Scene,
    Integrator,
    Sensor,
    Film,
    RFilter,
    Sampler,
    Shape,
    Bsdf,
    Texture,
    Emitter
};

// The XML tag of a node kind ("bsdf", "rfilter", ...).
const char* NodeKindName(NodeKind kind);

// A colour given as <rgb> or <spectrum> (converted to RGB when parsed).
struct ColorValue {
    Rgb rgb;
    bool fromSpectrum = false;
};

using PropertyValue =
    std::variant<int64_t, double, bool, std::string, Vec3f, ColorValue, Transform>;

// The XML tag that writes each PropertyValue alternative, for messages.
const char* PropertyTypeName(const PropertyValue& value);

struct Property {
    std::string name;
    PropertyValue value;
    SourceLocation where;
    mutable bool consumed = false;
};

struct SceneNode;

// A nested object or a <ref>; `name` is the parameter it binds to, empty for an unnamed one.
struct ChildNode {
    std::string name;
    std::shared_ptr<const SceneNode> node;
    SourceLocation where;
    mutable bool consumed = false;
};

struct SceneNode {
    NodeKind kind = NodeKind::Scene;
    std::string type; // plugin name: "diffuse", "obj", ...
    std::string id;
    SourceLocation where;
    bool legacyDialect = false; // written in a version < 2.0 file (0.5-only settings tolerated)
    std::vector<Property> properties;
    std::vector<ChildNode> children;

    // "<bsdf type="diffuse">" for messages.
    std::string Describe() const;
};

} // namespace aether::rt
