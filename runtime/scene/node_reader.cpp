#include "scene/node_reader.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace aether::rt {

namespace {

// Mitsuba 0.5 parameters that steer features Aether does not have (tonemapping of ldrfilm,
// render banners, per-shape normal checks): accepted so that old scenes load, with a warning.
constexpr std::array<std::string_view, 10> kLegacyParameters = {
    "strict_normals",     "ext_eta",   "gamma", "banner",
    "tonemap_method",     "exposure",  "key",   "burn",
    "high_quality_edges", "attach_log"};

} // namespace

void NodeReader::NoteQueried(std::string_view name) const {
    if (std::find(queried_.begin(), queried_.end(), name) == queried_.end()) {
        queried_.emplace_back(name);
    }
}

const Property* NodeReader::Find(std::string_view name) const {
    NoteQueried(name);
    for (const Property& p : node_.properties) {
        if (p.name == name) {
            return &p;
        }
    }
    return nullptr;
}

bool NodeReader::Has(std::string_view name) const {
    return Find(name) != nullptr;
}

const Property* NodeReader::Take(std::string_view name) {
    const Property* p = Find(name);
    if (p) {
        p->consumed = true;
    }
    return p;
}

void NodeReader::Fail(const std::string& message) const {
    throw SceneError(node_.where, message);
}

void NodeReader::FailAt(const Property& p, const std::string& message) const {
    throw SceneError(p.where, message);
}

void NodeReader::FailAtParameter(std::string_view name, const std::string& message) const {
    const Property* p = Find(name);
    throw SceneError(p ? p->where : node_.where, message);
}

void NodeReader::WrongType(const Property& p, const char* expected) const {
    FailAt(p, "parameter '" + p.name + "' of " + node_.Describe() + " must be " + expected
                  + ", not " + PropertyTypeName(p.value));
}

int64_t NodeReader::Integer(std::string_view name, int64_t fallback) {
    const Property* p = Take(name);
    if (!p) {
        return fallback;
    }
    if (const auto* v = std::get_if<int64_t>(&p->value)) {
        return *v;
    }
    WrongType(*p, "an integer");
}

std::optional<float> NodeReader::OptionalFloat(std::string_view name) {
    const Property* p = Take(name);
    if (!p) {
        return std::nullopt;
    }
    double v = 0;
    if (const auto* d = std::get_if<double>(&p->value)) {
        v = *d;
    } else if (const auto* i = std::get_if<int64_t>(&p->value)) {
        v = static_cast<double>(*i);
    } else {
        WrongType(*p, "a float");
    }
    if (!std::isfinite(v) || std::abs(v) > std::numeric_limits<float>::max()) {
        FailAt(*p, "parameter '" + p->name + "' is not a finite float");
    }
    return static_cast<float>(v);
}

float NodeReader::Float(std::string_view name, float fallback) {
    return OptionalFloat(name).value_or(fallback);
}

bool NodeReader::Boolean(std::string_view name, bool fallback) {
    const Property* p = Take(name);
    if (!p) {
        return fallback;
    }
    if (const auto* v = std::get_if<bool>(&p->value)) {
        return *v;
    }
    WrongType(*p, "a boolean");
}

std::optional<std::string> NodeReader::OptionalString(std::string_view name) {
    const Property* p = Take(name);
    if (!p) {
        return std::nullopt;
    }
    if (const auto* v = std::get_if<std::string>(&p->value)) {
        return *v;
    }
    WrongType(*p, "a string");
}

std::string NodeReader::String(std::string_view name, std::string fallback) {
    return OptionalString(name).value_or(std::move(fallback));
}

Vec3f NodeReader::Point(std::string_view name, Vec3f fallback) {
    const Property* p = Take(name);
    if (!p) {
        return fallback;
    }
    if (const auto* v = std::get_if<Vec3f>(&p->value)) {
        return *v;
    }
    WrongType(*p, "a point or vector");
}

Rgb NodeReader::Color(std::string_view name, Rgb fallback) {
    const Property* p = Take(name);
    if (!p) {
        return fallback;
    }
    if (const auto* c = std::get_if<ColorValue>(&p->value)) {
        return c->rgb;
    }
    if (const auto* d = std::get_if<double>(&p->value)) {
        return Rgb(static_cast<float>(*d));
    }
    if (const auto* i = std::get_if<int64_t>(&p->value)) {
        return Rgb(static_cast<float>(*i));
    }
    WrongType(*p, "an rgb or spectrum");
}

Transform NodeReader::TransformProperty(std::string_view name) {
    const Property* p = Take(name);
    if (!p) {
        return {};
    }
    if (const auto* t = std::get_if<Transform>(&p->value)) {
        return *t;
    }
    WrongType(*p, "a transform");
}

const ChildNode* NodeReader::TakeNamedChild(std::string_view name) {
    NoteQueried(name);
    for (const ChildNode& c : node_.children) {
        if (c.name == name) {
            c.consumed = true;
            return &c;
        }
    }
    return nullptr;
}

std::vector<const ChildNode*> NodeReader::TakeChildren(NodeKind kind) {
    std::vector<const ChildNode*> out;
    for (const ChildNode& c : node_.children) {
        if (c.name.empty() && c.node->kind == kind) {
            c.consumed = true;
            out.push_back(&c);
        }
    }
    return out;
}

void NodeReader::Finish() {
    for (const Property& p : node_.properties) {
        if (p.consumed) {
            continue;
        }
        if (node_.legacyDialect
            && std::find(kLegacyParameters.begin(), kLegacyParameters.end(), p.name)
                   != kLegacyParameters.end()) {
            p.consumed = true;
            warnings_.push_back(p.where.ToString() + ": warning: parameter '" + p.name + "' of "
                                + node_.Describe()
                                + " is a Mitsuba 0.5 setting without effect "
                                  "here; ignored");
            continue;
        }
        std::string expected;
        for (const std::string& name : queried_) {
            expected += (expected.empty() ? "" : ", ") + name;
        }
        FailAt(p, "unused parameter '" + p.name + "' in " + node_.Describe()
                      + (expected.empty() ? " (this plugin takes no parameters)"
                                          : " (its parameters: " + expected + ")"));
    }
    for (const ChildNode& c : node_.children) {
        if (!c.consumed) {
            throw SceneError(c.where, "unexpected " + c.node->Describe()
                                          + (c.name.empty() ? "" : " named '" + c.name + "'")
                                          + " inside " + node_.Describe());
        }
    }
}

} // namespace aether::rt
