// The scene loader's top level: integrator, sensors (with film, filter and sampler), shapes
// and emitters. BSDFs and textures are in bsdf_loader.cpp.
#include "scene/scene_loader.h"

#include "scene/loader_context.h"

#include <cmath>
#include <cstdio>
#include <numbers>

namespace aether::rt {

std::string ResolveFile(const NodeReader& reader, const Property& p, const char* what) {
    const auto* name = std::get_if<std::string>(&p.value);
    if (!name) {
        reader.FailAt(p, std::string("parameter '") + p.name + "' must be a string (a file name)");
    }
    std::filesystem::path path(*name);
    if (path.is_relative()) {
        path = std::filesystem::path(p.where.file).parent_path() / path;
    }
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec)) {
        reader.FailAt(p, std::string("cannot find ") + what + " \"" + path.string()
                             + "\" (parameter '" + p.name + "' of " + reader.Node().Describe()
                             + ")");
    }
    return path.string();
}

std::string ReadFileParameter(NodeReader& reader, std::string_view name, const char* what) {
    const Property* p = reader.Take(name);
    if (!p) {
        reader.Fail(reader.Node().Describe() + " needs a '" + std::string(name) + "' parameter ("
                    + what + ")");
    }
    return ResolveFile(reader, *p, what);
}

float ReadPositive(NodeReader& reader, std::string_view name, float fallback, bool allowZero) {
    const float v = reader.Float(name, fallback);
    if (allowZero ? !(v >= 0) : !(v > 0)) {
        reader.FailAtParameter(name, "parameter '" + std::string(name) + "' of "
                                         + reader.Node().Describe() + " must be "
                                         + (allowZero ? ">= 0" : "> 0"));
    }
    return v;
}

int ReadMaxDepth(NodeReader& integrator, int fallback) {
    const int64_t depth = integrator.Integer("max_depth", fallback);
    if (depth < -1 || depth > 1 << 20) {
        integrator.FailAtParameter("max_depth", "max_depth must be -1 (unbounded) or a depth >= 0");
    }
    return static_cast<int>(depth);
}

namespace {

int ReadPositiveInt(NodeReader& reader, std::string_view name, int fallback) {
    const int64_t v = reader.Integer(name, fallback);
    if (v <= 0 || v > (1 << 24)) {
        reader.FailAtParameter(name, "parameter '" + std::string(name) + "' of "
                                         + reader.Node().Describe()
                                         + " must be a positive integer");
    }
    return static_cast<int>(v);
}

// At most one unnamed nested object of `kind`.
const SceneNode* TakeOptionalChild(NodeReader& reader, NodeKind kind) {
    const std::vector<const ChildNode*> children = reader.TakeChildren(kind);
    if (children.size() > 1) {
        throw SceneError(children[1]->where, reader.Node().Describe() + " takes at most one <"
                                                 + NodeKindName(kind) + ">");
    }
    return children.empty() ? nullptr : children[0]->node.get();
}

void ReadFilter(const SceneNode& node, FilmDesc& film, std::vector<std::string>& warnings) {
    NodeReader reader(node, warnings);
    if (node.type == "box") {
        film.filter = FilmDesc::Filter::Box;
        film.filterRadius = ReadPositive(reader, "radius", 0.5f);
    } else if (node.type == "gaussian") {
        film.filter = FilmDesc::Filter::Gaussian;
        film.filterStddev = ReadPositive(reader, "stddev", 0.5f);
        film.filterRadius = 4 * film.filterStddev;
    } else {
        reader.Fail("unknown reconstruction filter \"" + node.type
                    + "\" (supported: box, gaussian)");
    }
    reader.Finish();
}

FilmDesc ReadFilm(const SceneNode* node, std::vector<std::string>& warnings) {
    FilmDesc film;
    if (!node) {
        return film;
    }
    NodeReader reader(*node, warnings);
    film.where = node->where;
    if (node->type == "hdrfilm") {
        film.type = FilmDesc::Type::HdrFilm;
        film.fileFormat = reader.String("file_format", "openexr");
        if (film.fileFormat != "openexr" && film.fileFormat != "exr" && film.fileFormat != "pfm"
            && film.fileFormat != "rgbe" && film.fileFormat != "hdr") {
            reader.FailAtParameter("file_format", "unknown file_format \"" + film.fileFormat
                                                      + "\" (expected openexr, pfm or rgbe)");
        }
        film.componentFormat = reader.String("component_format", "float16");
    } else if (node->type == "ldrfilm") {
        film.type = FilmDesc::Type::LdrFilm;
        film.fileFormat = reader.String("file_format", "png");
        if (film.fileFormat != "png" && film.fileFormat != "jpeg") {
            reader.FailAtParameter("file_format", "unknown file_format \"" + film.fileFormat
                                                      + "\" (expected png or jpeg)");
        }
        film.componentFormat = "uint8";
    } else {
        reader.Fail("unknown film plugin \"" + node->type + "\" (supported: hdrfilm, ldrfilm)");
    }
    film.width = ReadPositiveInt(reader, "width", 768);
    film.height = ReadPositiveInt(reader, "height", 576);
    if (static_cast<int64_t>(film.width) * film.height > (int64_t{1} << 28)) {
        reader.Fail("a film of " + std::to_string(film.width) + " x " + std::to_string(film.height)
                    + " pixels is too large");
    }
    film.pixelFormat = reader.String("pixel_format", "rgb");
    if (film.pixelFormat != "rgb" && film.pixelFormat != "rgba"
        && film.pixelFormat != "luminance") {
        reader.FailAtParameter("pixel_format", "unknown pixel_format \"" + film.pixelFormat
                                                   + "\" (expected rgb, rgba or luminance)");
    }
    if (const SceneNode* filter = TakeOptionalChild(reader, NodeKind::RFilter)) {
        ReadFilter(*filter, film, warnings);
    }
    reader.Finish();
    return film;
}

SamplerDesc ReadSampler(const SceneNode* node, std::vector<std::string>& warnings) {
    SamplerDesc sampler;
    if (!node) {
        return sampler;
    }
    NodeReader reader(*node, warnings);
    if (node->type != "independent") {
        reader.Fail("unknown sampler plugin \"" + node->type + "\" (supported: independent)");
    }
    sampler.type = node->type;
    sampler.sampleCount = ReadPositiveInt(reader, "sample_count", 4);
    sampler.seed = static_cast<int>(reader.Integer("seed", 0));
    reader.Finish();
    return sampler;
}

SensorDesc ReadSensor(const SceneNode& node, std::vector<std::string>& warnings) {
    NodeReader reader(node, warnings);
    SensorDesc sensor;
    sensor.where = node.where;
    if (node.type == "perspective") {
        sensor.type = SensorDesc::Type::Perspective;
    } else if (node.type == "thinlens") {
        sensor.type = SensorDesc::Type::ThinLens;
        sensor.apertureRadius = ReadPositive(reader, "aperture_radius", 0.03f, true);
    } else {
        reader.Fail("unknown sensor plugin \"" + node.type
                    + "\" (supported: perspective, thinlens)");
    }
    sensor.toWorld = reader.TransformProperty("to_world");
    if (reader.Has("fov") && reader.Has("focal_length")) {
        reader.FailAtParameter("focal_length", "give either 'fov' or 'focal_length'");
    }
    if (const std::optional<std::string> focal = reader.OptionalString("focal_length")) {
        // "50mm": the horizontal field of view of a 36 mm wide film, as Mitsuba.
        float mm = 0;
        if (std::sscanf(focal->c_str(), "%fmm", &mm) != 1 || !(mm > 0)) {
            reader.FailAtParameter("focal_length", "focal_length must be of the form \"50mm\"");
        }
        sensor.fov = static_cast<float>(2 * std::atan(18.0 / mm) * 180 / std::numbers::pi);
        sensor.fovAxis = FovAxis::X;
    } else {
        sensor.fov = reader.Float("fov", 39.5978f);
        if (!(sensor.fov > 0 && sensor.fov < 180)) {
            reader.FailAtParameter("fov", "fov must lie in (0, 180) degrees");
        }
    }
    const std::string axis = reader.String("fov_axis", "x");
    const std::pair<std::string_view, FovAxis> axes[] = {{"x", FovAxis::X},
                                                         {"y", FovAxis::Y},
                                                         {"diagonal", FovAxis::Diagonal},
                                                         {"smaller", FovAxis::Smaller},
                                                         {"larger", FovAxis::Larger}};
    bool knownAxis = false;
    for (const auto& [name, value] : axes) {
        if (axis == name) {
            sensor.fovAxis = value;
            knownAxis = true;
        }
    }
    if (!knownAxis) {
        reader.FailAtParameter("fov_axis", "unknown fov_axis \"" + axis
                                               + "\" (expected x, y, diagonal, smaller or "
                                                 "larger)");
    }
    sensor.nearClip = ReadPositive(reader, "near_clip", 0.01f);
    sensor.farClip = ReadPositive(reader, "far_clip", 10000.0f);
    if (!(sensor.farClip > sensor.nearClip)) {
        reader.FailAtParameter("far_clip", "far_clip must exceed near_clip");
    }
    sensor.focusDistance = ReadPositive(reader, "focus_distance", sensor.farClip);
    sensor.film = ReadFilm(TakeOptionalChild(reader, NodeKind::Film), warnings);
    sensor.sampler = ReadSampler(TakeOptionalChild(reader, NodeKind::Sampler), warnings);
    reader.Finish();
    return sensor;
}

int ReadEmitter(LoaderContext& ctx, const SceneNode& node, int shape) {
    NodeReader reader(node, ctx.scene.warnings);
    EmitterDesc emitter;
    emitter.where = node.where;
    emitter.shape = shape;
    if (node.type == "area") {
        if (shape < 0) {
            reader.Fail("an area emitter must be nested in the <shape> it is attached to");
        }
        emitter.type = EmitterDesc::Type::Area;
        emitter.radiance = reader.Color("radiance", Rgb(1));
    } else if (shape >= 0) {
        reader.Fail("only an area emitter can be nested in a <shape>, not \"" + node.type + "\"");
    } else if (node.type == "point") {
        emitter.type = EmitterDesc::Type::Point;
        emitter.intensity = reader.Color("intensity", Rgb(1));
        emitter.toWorld = reader.TransformProperty("to_world");
        emitter.position = reader.Point("position", emitter.toWorld.ApplyPoint({0, 0, 0}));
    } else if (node.type == "constant") {
        emitter.type = EmitterDesc::Type::Constant;
        emitter.radiance = reader.Color("radiance", Rgb(1));
    } else if (node.type == "envmap") {
        emitter.type = EmitterDesc::Type::Envmap;
        emitter.filename = ReadFileParameter(reader, "filename", "environment map");
        emitter.scale = ReadPositive(reader, "scale", 1.0f, true);
        emitter.toWorld = reader.TransformProperty("to_world");
    } else {
        reader.Fail("unknown emitter plugin \"" + node.type
                    + "\" (supported: area, point, constant, envmap)");
    }
    emitter.samplingWeight = ReadPositive(reader, "sampling_weight", 1.0f);
    reader.Finish();
    ctx.scene.emitters.push_back(std::move(emitter));
    return static_cast<int>(ctx.scene.emitters.size()) - 1;
}

int DefaultBsdf(LoaderContext& ctx) {
    if (ctx.defaultBsdf < 0) {
        ctx.scene.bsdfs.push_back(BsdfDesc{});
        ctx.defaultBsdf = static_cast<int>(ctx.scene.bsdfs.size()) - 1;
    }
    return ctx.defaultBsdf;
}

void ReadShape(LoaderContext& ctx, const SceneNode& node) {
    NodeReader reader(node, ctx.scene.warnings);
    ShapeDesc shape;
    shape.id = node.id;
    shape.where = node.where;
    using Type = ShapeDesc::Type;
    const std::pair<std::string_view, Type> types[] = {{"obj", Type::Obj},
                                                       {"ply", Type::Ply},
                                                       {"serialized", Type::Serialized},
                                                       {"rectangle", Type::Rectangle},
                                                       {"cube", Type::Cube},
                                                       {"disk", Type::Disk},
                                                       {"sphere", Type::Sphere}};
    bool known = false;
    for (const auto& [name, type] : types) {
        if (node.type == name) {
            shape.type = type;
            known = true;
        }
    }
    if (!known) {
        reader.Fail("unknown shape plugin \"" + node.type
                    + "\" (supported: obj, ply, serialized, rectangle, cube, disk, sphere)");
    }
    shape.toWorld = reader.TransformProperty("to_world");
    shape.flipNormals = reader.Boolean("flip_normals", false);
    switch (shape.type) {
    case Type::Obj:
    case Type::Ply:
    case Type::Serialized:
        shape.filename = ReadFileParameter(reader, "filename", "mesh file");
        shape.faceNormals = reader.Boolean("face_normals", false);
        if (shape.type == Type::Serialized) {
            const int64_t index = reader.Integer("shape_index", 0);
            if (index < 0 || index > (1 << 30)) {
                reader.FailAtParameter("shape_index", "shape_index must be >= 0");
            }
            shape.shapeIndex = static_cast<int>(index);
        } else {
            shape.flipTexCoords = reader.Boolean("flip_tex_coords", shape.type == Type::Obj);
        }
        break;
    case Type::Sphere:
        shape.center = reader.Point("center", {0, 0, 0});
        shape.radius = ReadPositive(reader, "radius", 1.0f);
        break;
    case Type::Rectangle:
    case Type::Cube:
    case Type::Disk:
        break;
    }
    const std::vector<const ChildNode*> bsdfs = reader.TakeChildren(NodeKind::Bsdf);
    if (bsdfs.size() > 1) {
        throw SceneError(bsdfs[1]->where, "a <shape> takes at most one BSDF");
    }
    shape.bsdf = bsdfs.empty() ? DefaultBsdf(ctx) : ReadBsdf(ctx, *bsdfs[0]->node);
    ctx.scene.shapes.push_back(shape);
    const int shapeIndex = static_cast<int>(ctx.scene.shapes.size()) - 1;
    if (const SceneNode* emitter = TakeOptionalChild(reader, NodeKind::Emitter)) {
        ctx.scene.shapes[static_cast<size_t>(shapeIndex)].emitter =
            ReadEmitter(ctx, *emitter, shapeIndex);
        // As in Mitsuba 3: an emitter without a BSDF of its own reflects nothing.
        if (bsdfs.empty()) {
            BsdfDesc black;
            black.reflectance = ColorParam{Rgb(0.0f)};
            ctx.scene.bsdfs.push_back(black);
            ctx.scene.shapes[static_cast<size_t>(shapeIndex)].bsdf =
                static_cast<int>(ctx.scene.bsdfs.size()) - 1;
        }
    }
    reader.Finish();
}

} // namespace

SceneDescription DescribeScene(const ParsedScene& parsed) {
    SceneDescription scene;
    scene.file = parsed.root->where.file;
    scene.warnings = parsed.warnings;
    LoaderContext ctx{scene, {}, {}, -1};
    NodeReader root(*parsed.root, scene.warnings);
    for (const ChildNode& child : parsed.root->children) {
        child.consumed = true;
        const SceneNode& node = *child.node;
        switch (node.kind) {
        case NodeKind::Integrator:
            if (scene.integrator.node) {
                throw SceneError(child.where, "a scene has at most one <integrator> (the first is "
                                              "at "
                                                  + scene.integrator.node->where.ToString() + ")");
            }
            scene.integrator = {node.type, child.node};
            break;
        case NodeKind::Sensor:
            scene.sensors.push_back(ReadSensor(node, scene.warnings));
            break;
        case NodeKind::Shape:
            ReadShape(ctx, node);
            break;
        case NodeKind::Bsdf:
            ReadBsdf(ctx, node);
            break;
        case NodeKind::Texture:
            ReadTexture(ctx, node);
            break;
        case NodeKind::Emitter:
            ReadEmitter(ctx, node, -1);
            break;
        case NodeKind::Film:
        case NodeKind::Sampler:
            throw SceneError(child.where, node.Describe() + " belongs inside a <sensor>");
        case NodeKind::RFilter:
            throw SceneError(child.where, node.Describe() + " belongs inside a <film>");
        case NodeKind::Scene:
            throw SceneError(child.where, "<scene> cannot be nested");
        }
    }
    root.Finish();
    return scene;
}

SceneDescription LoadSceneDescription(const std::filesystem::path& path,
                                      const SceneParameters& params) {
    return DescribeScene(ParseSceneFile(path, params));
}

SceneDescription LoadSceneDescriptionFromString(std::string_view xml, const std::string& fileName,
                                                const SceneParameters& params) {
    return DescribeScene(ParseSceneString(xml, fileName, params));
}

} // namespace aether::rt
