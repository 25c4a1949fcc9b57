#include "scene/xml_parser.h"

#include "math/frame.h"
#include "scene/spectrum.h"
#include "scene/xml_values.h"

#include <pugixml.hpp>

#include <algorithm>
#include <cctype>
#include <fstream>
#include <initializer_list>
#include <optional>
#include <sstream>

namespace aether::rt {

namespace {

constexpr int kMaxIncludeDepth = 32;

// One XML document being read: its name for messages, its directory for relative paths and
// the offsets of its line starts, since pugixml reports positions as byte offsets.
struct Document {
    std::string name;
    std::filesystem::path dir;
    std::vector<size_t> lineStarts;
    bool legacyDialect = false; // version < 2.0: camelCase names are upgraded

    SourceLocation Where(const pugi::xml_node& node) const {
        return WhereOffset(node.offset_debug());
    }
    SourceLocation WhereOffset(ptrdiff_t offset) const {
        if (offset < 0) {
            return {name, 0};
        }
        const auto it =
            std::upper_bound(lineStarts.begin(), lineStarts.end(), static_cast<size_t>(offset));
        return {name, static_cast<int>(it - lineStarts.begin())};
    }
};

std::optional<NodeKind> ObjectKind(std::string_view tag) {
    static const std::pair<std::string_view, NodeKind> kKinds[] = {
        {"integrator", NodeKind::Integrator},
        {"sensor", NodeKind::Sensor},
        {"film", NodeKind::Film},
        {"rfilter", NodeKind::RFilter},
        {"sampler", NodeKind::Sampler},
        {"shape", NodeKind::Shape},
        {"bsdf", NodeKind::Bsdf},
        {"texture", NodeKind::Texture},
        {"emitter", NodeKind::Emitter},
    };
    for (const auto& [name, kind] : kKinds) {
        if (name == tag) {
            return kind;
        }
    }
    return std::nullopt;
}

class Parser {
public:
    Parser(const SceneParameters& params, std::vector<std::string>& warnings)
        : params_(params.begin(), params.end()), warnings_(warnings) {}

    std::shared_ptr<SceneNode> ParseRoot(std::string_view xml, const std::string& name,
                                         const std::filesystem::path& dir) {
        auto scene = std::make_shared<SceneNode>();
        scene->kind = NodeKind::Scene;
        ParseDocument(xml, name, dir, *scene, 0);
        return scene;
    }

private:
    void ParseDocument(std::string_view xml, const std::string& name,
                       const std::filesystem::path& dir, SceneNode& into, int depth) {
        Document doc{name, dir, {0}, false};
        for (size_t i = 0; i < xml.size(); ++i) {
            if (xml[i] == '\n') {
                doc.lineStarts.push_back(i + 1);
            }
        }
        pugi::xml_document xmlDoc;
        const pugi::xml_parse_result result = xmlDoc.load_buffer(xml.data(), xml.size());
        if (!result) {
            throw SceneError(doc.WhereOffset(result.offset),
                             std::string("malformed XML: ") + result.description());
        }
        const pugi::xml_node root = xmlDoc.document_element();
        if (std::string_view(root.name()) != "scene") {
            throw SceneError(doc.Where(root), "the root element must be <scene>, not <"
                                                  + std::string(root.name()) + ">");
        }
        CheckAttributes(doc, root, {"version"});
        const pugi::xml_attribute version = root.attribute("version");
        if (!version) {
            throw SceneError(doc.Where(root),
                             "<scene> needs a version attribute (e.g. version=\"3.0.0\")");
        }
        doc.legacyDialect = ParseVersionMajor(version.value(), doc.Where(root)) < 2;
        if (into.where.file.empty()) {
            into.where = doc.Where(root);
        }
        ParseChildren(doc, root, into, false, depth);
    }

    void CheckAttributes(const Document& doc, const pugi::xml_node& node,
                         std::initializer_list<std::string_view> allowed) {
        for (const pugi::xml_attribute& a : node.attributes()) {
            if (std::find(allowed.begin(), allowed.end(), std::string_view(a.name()))
                == allowed.end()) {
                std::string list;
                for (std::string_view s : allowed) {
                    list += (list.empty() ? "" : ", ") + std::string(s);
                }
                throw SceneError(doc.Where(node), "unexpected attribute '" + std::string(a.name())
                                                      + "' in <" + node.name()
                                                      + "> (expected: " + list + ")");
            }
        }
    }

    // The attribute's value with $name references substituted.
    std::optional<std::string> Attribute(const Document& doc, const pugi::xml_node& node,
                                         const char* name) {
        const pugi::xml_attribute a = node.attribute(name);
        if (!a) {
            return std::nullopt;
        }
        const std::string_view raw = a.value();
        std::string out;
        for (size_t i = 0; i < raw.size(); ++i) {
            if (raw[i] != '$') {
                out += raw[i];
                continue;
            }
            size_t end = i + 1;
            while (end < raw.size()
                   && (std::isalnum(static_cast<unsigned char>(raw[end])) || raw[end] == '_')) {
                ++end;
            }
            const std::string key(raw.substr(i + 1, end - i - 1));
            const auto it = params_.find(key);
            if (key.empty() || it == params_.end()) {
                throw SceneError(doc.Where(node), "undefined parameter $" + key + " in attribute '"
                                                      + name
                                                      + "' (give it a <default> or pass it)");
            }
            out += it->second;
            i = end - 1;
        }
        return out;
    }

    std::string Required(const Document& doc, const pugi::xml_node& node, const char* name) {
        std::optional<std::string> v = Attribute(doc, node, name);
        if (!v) {
            throw SceneError(doc.Where(node),
                             "<" + std::string(node.name()) + "> needs a '" + name + "' attribute");
        }
        return *v;
    }

    double Number(const Document& doc, const pugi::xml_node& node, std::string_view text,
                  const char* what) {
        return ParseNumber(text, doc.Where(node), what);
    }

    std::vector<double> Numbers(const Document& doc, const pugi::xml_node& node,
                                std::string_view text, const char* what) {
        return ParseNumbers(text, doc.Where(node), what);
    }

    // A point/vector: value="x, y, z" or x=, y=, z= (missing components are `fill`).
    Vec3f ParseVec3(const Document& doc, const pugi::xml_node& node, float fill) {
        if (std::optional<std::string> value = Attribute(doc, node, "value")) {
            if (node.attribute("x") || node.attribute("y") || node.attribute("z")) {
                throw SceneError(doc.Where(node), "<" + std::string(node.name())
                                                      + "> has both 'value' and x/y/z attributes");
            }
            const std::vector<double> v = Numbers(doc, node, *value, "a 3-vector");
            if (v.size() == 1) {
                return Vec3f(static_cast<float>(v[0]), static_cast<float>(v[0]),
                             static_cast<float>(v[0]));
            }
            if (v.size() != 3) {
                throw SceneError(doc.Where(node), "expected 3 components in \"" + *value
                                                      + "\", found " + std::to_string(v.size()));
            }
            return {static_cast<float>(v[0]), static_cast<float>(v[1]), static_cast<float>(v[2])};
        }
        Vec3f r{fill, fill, fill};
        const char* axes[] = {"x", "y", "z"};
        for (int i = 0; i < 3; ++i) {
            if (std::optional<std::string> c = Attribute(doc, node, axes[i])) {
                r[i] = static_cast<float>(Number(doc, node, *c, axes[i]));
            }
        }
        return r;
    }

    void ParseChildren(const Document& doc, const pugi::xml_node& parent, SceneNode& owner,
                       bool withinEmitter, int depth) {
        for (const pugi::xml_node& child : parent.children()) {
            if (child.type() == pugi::node_pcdata || child.type() == pugi::node_cdata) {
                if (!Trim(child.value()).empty()) {
                    throw SceneError(doc.Where(parent),
                                     "unexpected text inside <" + std::string(parent.name()) + ">");
                }
                continue;
            }
            if (child.type() != pugi::node_element) {
                continue;
            }
            ParseElement(doc, child, owner, withinEmitter, depth);
        }
    }

    std::string PropertyName(const Document& doc, const pugi::xml_node& node,
                             const SceneNode& owner) {
        std::string name = Required(doc, node, "name");
        if (doc.legacyDialect) {
            name = CamelToSnake(name);
            if (owner.kind == NodeKind::Bsdf && owner.type == "diffuse"
                && name == "diffuse_reflectance") {
                name = "reflectance";
            }
        }
        return name;
    }

    void AddProperty(const Document& doc, const pugi::xml_node& node, SceneNode& owner,
                     std::string name, PropertyValue value) {
        for (const Property& p : owner.properties) {
            if (p.name == name) {
                throw SceneError(doc.Where(node), "parameter '" + name + "' of " + owner.Describe()
                                                      + " was already given at line "
                                                      + std::to_string(p.where.line));
            }
        }
        owner.properties.push_back({std::move(name), std::move(value), doc.Where(node), false});
    }

    void ParseElement(const Document& doc, const pugi::xml_node& node, SceneNode& owner,
                      bool withinEmitter, int depth) {
        const std::string_view tag = node.name();
        if (std::optional<NodeKind> kind = ObjectKind(tag)) {
            ParseObject(doc, node, *kind, owner, withinEmitter, depth);
        } else if (tag == "integer" || tag == "float" || tag == "boolean" || tag == "string") {
            CheckAttributes(doc, node, {"name", "value"});
            std::string name = PropertyName(doc, node, owner);
            const std::string value = Required(doc, node, "value");
            AddProperty(doc, node, owner, std::move(name), ParseScalar(doc, node, tag, value));
        } else if (tag == "point" || tag == "vector") {
            CheckAttributes(doc, node, {"name", "value", "x", "y", "z"});
            std::string name = PropertyName(doc, node, owner);
            AddProperty(doc, node, owner, std::move(name), ParseVec3(doc, node, 0.0f));
        } else if (tag == "rgb") {
            CheckAttributes(doc, node, {"name", "value"});
            std::string name = PropertyName(doc, node, owner);
            const Vec3f v = ParseVec3(doc, node, 0.0f);
            AddProperty(doc, node, owner, std::move(name), ColorValue{{v.x, v.y, v.z}, false});
        } else if (tag == "spectrum") {
            CheckAttributes(doc, node, {"name", "value", "filename"});
            std::string name = PropertyName(doc, node, owner);
            AddProperty(doc, node, owner, std::move(name),
                        ColorValue{ParseSpectrum(doc, node, !withinEmitter), true});
        } else if (tag == "transform") {
            CheckAttributes(doc, node, {"name"});
            std::string name = PropertyName(doc, node, owner);
            AddProperty(doc, node, owner, std::move(name), ParseTransform(doc, node));
        } else if (tag == "ref") {
            CheckAttributes(doc, node, {"id", "name"});
            const std::string id = Required(doc, node, "id");
            const auto it = ids_.find(id);
            if (it == ids_.end()) {
                throw SceneError(doc.Where(node), "reference to undefined id \"" + id
                                                      + "\" (objects must be defined before use)");
            }
            std::string name;
            if (node.attribute("name")) {
                name = PropertyName(doc, node, owner);
            }
            owner.children.push_back({std::move(name), it->second, doc.Where(node), false});
        } else if (tag == "default") {
            CheckAttributes(doc, node, {"name", "value"});
            const std::string name = Required(doc, node, "name");
            const std::string value = Required(doc, node, "value");
            params_.try_emplace(name, value);
        } else if (tag == "include") {
            CheckAttributes(doc, node, {"filename"});
            ParseInclude(doc, node, owner, depth);
        } else if (tag == "alias") {
            CheckAttributes(doc, node, {"id", "as"});
            const std::string id = Required(doc, node, "id");
            const std::string as = Required(doc, node, "as");
            const auto it = ids_.find(id);
            if (it == ids_.end()) {
                throw SceneError(doc.Where(node), "alias of undefined id \"" + id + "\"");
            }
            RegisterId(doc, node, as, it->second);
        } else {
            throw SceneError(doc.Where(node),
                             "unknown element <" + std::string(tag)
                                 + "> (expected an object such as <shape> or <bsdf>, a property "
                                   "such as <float>, <rgb> or <transform>, or <ref>, <default>, "
                                   "<include>, <alias>)");
        }
    }

    PropertyValue ParseScalar(const Document& doc, const pugi::xml_node& node, std::string_view tag,
                              const std::string& value) {
        if (tag == "string") {
            return value;
        }
        if (tag == "boolean") {
            return ParseBoolean(value, doc.Where(node));
        }
        if (tag == "integer") {
            return ParseInteger(value, doc.Where(node));
        }
        return Number(doc, node, value, "a float");
    }

    Rgb ParseSpectrum(const Document& doc, const pugi::xml_node& node, bool bounded) {
        std::optional<std::string> value = Attribute(doc, node, "value");
        std::optional<std::string> file = Attribute(doc, node, "filename");
        if (value.has_value() == file.has_value()) {
            throw SceneError(doc.Where(node), "<spectrum> needs exactly one of 'value' and "
                                              "'filename'");
        }
        std::vector<float> lambda, values;
        if (file) {
            ReadSpectrumFile(doc, node, *file, lambda, values);
        } else {
            const std::vector<std::string> tokens = SplitList(*value);
            if (tokens.size() == 1 && tokens[0].find(':') == std::string::npos) {
                return Rgb(static_cast<float>(Number(doc, node, tokens[0], "a spectrum")));
            }
            for (const std::string& token : tokens) {
                const size_t colon = token.find(':');
                if (colon == std::string::npos) {
                    throw SceneError(doc.Where(node), "spectrum entry \"" + token
                                                          + "\" is not of the form "
                                                            "wavelength:value");
                }
                lambda.push_back(
                    static_cast<float>(Number(doc, node, token.substr(0, colon), "a wavelength")));
                values.push_back(static_cast<float>(
                    Number(doc, node, token.substr(colon + 1), "a spectrum value")));
            }
        }
        if (lambda.size() < 2) {
            throw SceneError(doc.Where(node), "a sampled spectrum needs at least two wavelengths");
        }
        for (size_t i = 1; i < lambda.size(); ++i) {
            if (!(lambda[i] > lambda[i - 1])) {
                throw SceneError(doc.Where(node), "spectrum wavelengths must increase");
            }
        }
        const SpectrumToRgbResult rgb = SpectrumToRgb(lambda, values, bounded);
        if (rgb.clamped) {
            warnings_.push_back(doc.Where(node).ToString()
                                + ": warning: the spectrum lies outside the sRGB gamut and was "
                                  "clamped");
        }
        return rgb.rgb;
    }

    void ReadSpectrumFile(const Document& doc, const pugi::xml_node& node, const std::string& file,
                          std::vector<float>& lambda, std::vector<float>& values) {
        const std::filesystem::path path = doc.dir / file;
        std::ifstream in(path);
        if (!in) {
            throw SceneError(doc.Where(node),
                             "cannot open spectrum file \"" + path.string() + "\"");
        }
        std::string line;
        int lineNumber = 0;
        while (std::getline(in, line)) {
            ++lineNumber;
            const std::string text = Trim(line.substr(0, line.find('#')));
            if (text.empty()) {
                continue;
            }
            std::istringstream fields(text);
            float l = 0, v = 0;
            if (!(fields >> l >> v)) {
                throw SceneError({path.string(), lineNumber},
                                 "expected \"wavelength value\" (referenced from "
                                     + doc.Where(node).ToString() + ")");
            }
            lambda.push_back(l);
            values.push_back(v);
        }
    }

    Transform ParseTransform(const Document& doc, const pugi::xml_node& node) {
        Transform t;
        for (const pugi::xml_node& op : node.children()) {
            if (op.type() != pugi::node_element) {
                continue;
            }
            t = ParseTransformOp(doc, op) * t;
        }
        return t;
    }

    Transform ParseTransformOp(const Document& doc, const pugi::xml_node& op) {
        const std::string_view tag = op.name();
        if (tag == "translate") {
            CheckAttributes(doc, op, {"value", "x", "y", "z"});
            return Transform::Translate(ParseVec3(doc, op, 0.0f));
        }
        if (tag == "scale") {
            CheckAttributes(doc, op, {"value", "x", "y", "z"});
            const Vec3f s = ParseVec3(doc, op, 1.0f);
            if (s.x == 0 || s.y == 0 || s.z == 0) {
                throw SceneError(doc.Where(op), "a scale factor of 0 makes the transform singular");
            }
            return Transform::Scale(s);
        }
        if (tag == "rotate") {
            CheckAttributes(doc, op, {"value", "x", "y", "z", "angle"});
            const Vec3f axis = ParseVec3(doc, op, 0.0f);
            if (LengthSquared(axis) == 0) {
                throw SceneError(doc.Where(op), "<rotate> needs a non-zero axis (x, y, z)");
            }
            const std::string angle = Required(doc, op, "angle");
            return Transform::Rotate(axis, static_cast<float>(Number(doc, op, angle, "angle")));
        }
        if (tag == "matrix") {
            CheckAttributes(doc, op, {"value"});
            const std::vector<double> v =
                Numbers(doc, op, Required(doc, op, "value"), "a matrix entry");
            Mat4f m;
            if (v.size() == 16) {
                for (int i = 0; i < 16; ++i) {
                    m.m[i / 4][i % 4] = static_cast<float>(v[static_cast<size_t>(i)]);
                }
            } else if (v.size() == 9) {
                for (int i = 0; i < 9; ++i) {
                    m.m[i / 3][i % 3] = static_cast<float>(v[static_cast<size_t>(i)]);
                }
            } else {
                throw SceneError(doc.Where(op), "<matrix> needs 16 (4x4) or 9 (3x3) values, found "
                                                    + std::to_string(v.size()));
            }
            std::optional<Transform> t = Transform::FromMatrix(m);
            if (!t) {
                throw SceneError(doc.Where(op), "<matrix> is singular");
            }
            return *t;
        }
        if (tag == "lookat" || tag == "lookAt") {
            CheckAttributes(doc, op, {"origin", "target", "up"});
            const auto vec = [&](const char* name) {
                const std::vector<double> v =
                    Numbers(doc, op, Required(doc, op, name), "a 3-vector");
                if (v.size() != 3) {
                    throw SceneError(doc.Where(op),
                                     std::string("<lookat> '") + name + "' needs 3 components");
                }
                return Vec3f{static_cast<float>(v[0]), static_cast<float>(v[1]),
                             static_cast<float>(v[2])};
            };
            const Vec3f origin = vec("origin"), target = vec("target");
            const Vec3f up =
                op.attribute("up") ? vec("up") : Frame::FromZ(Normalize(target - origin)).t;
            std::optional<Transform> t = Transform::LookAt(origin, target, up);
            if (!t) {
                throw SceneError(doc.Where(op), "<lookat> is degenerate (origin equals target, or "
                                                "up is parallel to the view direction)");
            }
            return *t;
        }
        throw SceneError(doc.Where(op), "unknown transform <" + std::string(tag)
                                            + "> (expected translate, rotate, scale, matrix or "
                                              "lookat)");
    }

    void RegisterId(const Document& doc, const pugi::xml_node& node, const std::string& id,
                    std::shared_ptr<const SceneNode> target) {
        if (const auto it = ids_.find(id); it != ids_.end()) {
            throw SceneError(doc.Where(node), "id \"" + id + "\" is already used by "
                                                  + it->second->Describe() + " at "
                                                  + it->second->where.ToString());
        }
        ids_.emplace(id, std::move(target));
    }

    void ParseObject(const Document& doc, const pugi::xml_node& node, NodeKind kind,
                     SceneNode& owner, bool withinEmitter, int depth) {
        CheckAttributes(doc, node, {"type", "id", "name"});
        auto object = std::make_shared<SceneNode>();
        object->kind = kind;
        object->type = Required(doc, node, "type");
        object->id = Attribute(doc, node, "id").value_or("");
        object->where = doc.Where(node);
        object->legacyDialect = doc.legacyDialect;
        std::string name;
        if (node.attribute("name")) {
            name = PropertyName(doc, node, owner);
        }
        ParseChildren(doc, node, *object, withinEmitter || kind == NodeKind::Emitter, depth);
        if (!object->id.empty()) {
            RegisterId(doc, node, object->id, object);
        }
        owner.children.push_back({std::move(name), std::move(object), doc.Where(node), false});
    }

    void ParseInclude(const Document& doc, const pugi::xml_node& node, SceneNode& owner,
                      int depth) {
        const std::filesystem::path path = doc.dir / Required(doc, node, "filename");
        if (depth + 1 > kMaxIncludeDepth) {
            throw SceneError(doc.Where(node), "includes nest deeper than "
                                                  + std::to_string(kMaxIncludeDepth)
                                                  + " levels (a file includes itself?)");
        }
        std::ifstream in(path, std::ios::binary);
        if (!in) {
            throw SceneError(doc.Where(node),
                             "cannot open included file \"" + path.string() + "\"");
        }
        std::ostringstream text;
        text << in.rdbuf();
        ParseDocument(text.str(), path.string(), path.parent_path(), owner, depth + 1);
    }

    std::map<std::string, std::string, std::less<>> params_;
    std::map<std::string, std::shared_ptr<const SceneNode>> ids_;
    std::vector<std::string>& warnings_;
};

} // namespace

ParsedScene ParseSceneString(std::string_view xml, const std::string& fileName,
                             const SceneParameters& params) {
    ParsedScene parsed;
    Parser parser(params, parsed.warnings);
    parsed.root = parser.ParseRoot(xml, fileName, std::filesystem::path(fileName).parent_path());
    return parsed;
}

ParsedScene ParseSceneFile(const std::filesystem::path& path, const SceneParameters& params) {
    std::ifstream in(path, std::ios::binary);
    if (!in) {
        throw SceneError({path.string(), 0}, "cannot open scene file");
    }
    std::ostringstream text;
    text << in.rdbuf();
    return ParseSceneString(text.str(), path.string(), params);
}

} // namespace aether::rt
