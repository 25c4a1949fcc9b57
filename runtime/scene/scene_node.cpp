#include "scene/scene_node.h"

namespace aether::rt {

const char* NodeKindName(NodeKind kind) {
    switch (kind) {
    case NodeKind::Scene:
        return "scene";
    case NodeKind::Integrator:
        return "integrator";
    case NodeKind::Sensor:
        return "sensor";
    case NodeKind::Film:
        return "film";
    case NodeKind::RFilter:
        return "rfilter";
    case NodeKind::Sampler:
        return "sampler";
    case NodeKind::Shape:
        return "shape";
    case NodeKind::Bsdf:
        return "bsdf";
    case NodeKind::Texture:
        return "texture";
    case NodeKind::Emitter:
        return "emitter";
    }
    return "object";
}

const char* PropertyTypeName(const PropertyValue& value) {
    struct Names {
        const char* operator()(int64_t) const { return "integer"; }
        const char* operator()(double) const { return "float"; }
        const char* operator()(bool) const { return "boolean"; }
        const char* operator()(const std::string&) const { return "string"; }
        const char* operator()(Vec3f) const { return "point/vector"; }
        const char* operator()(const ColorValue& c) const {
            return c.fromSpectrum ? "spectrum" : "rgb";
        }
        const char* operator()(const Transform&) const { return "transform"; }
    };
    return std::visit(Names{}, value);
}

std::string SceneNode::Describe() const {
    std::string s = std::string("<") + NodeKindName(kind);
    if (!type.empty()) {
        s += " type=\"" + type + "\"";
    }
    if (!id.empty()) {
        s += " id=\"" + id + "\"";
    }
    return s + ">";
}

} // namespace aether::rt
