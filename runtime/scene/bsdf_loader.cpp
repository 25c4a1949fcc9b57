// The BSDF and texture plugins of the scene loader.
#include "scene/loader_context.h"
#include "scene/named_materials.h"

#include <array>
#include <utility>

namespace aether::rt {

namespace {

using BsdfType = BsdfDesc::Type;

constexpr std::array<std::pair<std::string_view, BsdfType>, 8> kBsdfTypes = {{
    {"diffuse", BsdfType::Diffuse},
    {"twosided", BsdfType::TwoSided},
    {"conductor", BsdfType::Conductor},
    {"roughconductor", BsdfType::RoughConductor},
    {"dielectric", BsdfType::Dielectric},
    {"roughdielectric", BsdfType::RoughDielectric},
    {"plastic", BsdfType::Plastic},
    {"roughplastic", BsdfType::RoughPlastic},
}};

// A colour parameter given inline (<rgb>, <spectrum>, <float>) or as a texture bound to `name`.
ColorParam ReadColor(LoaderContext& ctx, NodeReader& reader, std::string_view name, Rgb fallback) {
    if (reader.Has(name)) {
        return {reader.Color(name, fallback), -1};
    }
    if (const ChildNode* child = reader.TakeNamedChild(name)) {
        if (child->node->kind != NodeKind::Texture) {
            throw SceneError(child->where, "parameter '" + std::string(name) + "' of "
                                               + reader.Node().Describe()
                                               + " must be a colour or a <texture>, not "
                                               + child->node->Describe());
        }
        return {Rgb(0), ReadTexture(ctx, *child->node)};
    }
    return {fallback, -1};
}

// An index of refraction as a number or one of Mitsuba's names ("bk7", "air", ...).
float ReadIor(NodeReader& reader, std::string_view name, float fallback) {
    const Property* p = reader.Take(name);
    if (!p) {
        return fallback;
    }
    if (const auto* s = std::get_if<std::string>(&p->value)) {
        if (std::optional<float> ior = DielectricIor(*s)) {
            return *ior;
        }
        reader.FailAt(*p, "unknown index of refraction \"" + *s
                              + "\" (known: " + DielectricIorNames() + ")");
    }
    const float ior = reader.Float(name, fallback);
    if (!(ior > 0)) {
        reader.FailAt(*p, "index of refraction '" + p->name + "' must be > 0");
    }
    return ior;
}

void ReadMicrofacet(NodeReader& reader, BsdfDesc& bsdf, bool anisotropic) {
    const std::string distribution = reader.String("distribution", "beckmann");
    if (distribution == "beckmann") {
        bsdf.distribution = MicrofacetType::Beckmann;
    } else if (distribution == "ggx") {
        bsdf.distribution = MicrofacetType::Ggx;
    } else {
        reader.FailAtParameter("distribution", "unknown microfacet distribution \"" + distribution
                                                   + "\" (expected beckmann or ggx)");
    }
    if (anisotropic && (reader.Has("alpha_u") || reader.Has("alpha_v"))) {
        if (reader.Has("alpha")) {
            reader.FailAtParameter("alpha", "give either 'alpha' or 'alpha_u'/'alpha_v'");
        }
        bsdf.alphaU = ReadPositive(reader, "alpha_u", 0.1f);
        bsdf.alphaV = ReadPositive(reader, "alpha_v", 0.1f);
    } else {
        bsdf.alphaU = bsdf.alphaV = ReadPositive(reader, "alpha", 0.1f);
    }
    bsdf.sampleVisible = reader.Boolean("sample_visible", true);
}

void ReadConductor(NodeReader& reader, BsdfDesc& bsdf) {
    if (const Property* material = reader.Take("material")) {
        if (reader.Has("eta") || reader.Has("k")) {
            reader.FailAt(*material, "give either 'material' or 'eta' and 'k', not both");
        }
        const std::string name = reader.String("material", "none");
        const std::optional<ConductorIor> preset = ConductorPreset(name);
        if (!preset) {
            reader.FailAt(*material, "unknown conductor \"" + name
                                         + "\" (known: " + ConductorPresetNames() + ")");
        }
        bsdf.eta = preset->eta;
        bsdf.k = preset->k;
    } else if (reader.Has("eta") != reader.Has("k")) {
        reader.Fail(reader.Node().Describe() + " needs both 'eta' and 'k'");
    } else {
        bsdf.eta = reader.Color("eta", Rgb(0));
        bsdf.k = reader.Color("k", Rgb(1));
    }
}

} // namespace

int ReadBsdf(LoaderContext& ctx, const SceneNode& node) {
    if (const auto it = ctx.bsdfIndex.find(&node); it != ctx.bsdfIndex.end()) {
        return it->second;
    }
    NodeReader reader(node, ctx.scene.warnings);
    BsdfDesc bsdf;
    bsdf.id = node.id;
    bsdf.where = node.where;
    bool known = false;
    for (const auto& [name, type] : kBsdfTypes) {
        if (node.type == name) {
            bsdf.type = type;
            known = true;
        }
    }
    if (!known) {
        reader.Fail("unknown BSDF plugin \"" + node.type
                    + "\" (supported: diffuse, twosided, conductor, roughconductor, dielectric, "
                      "roughdielectric, plastic, roughplastic)");
    }
    switch (bsdf.type) {
    case BsdfType::Diffuse:
        bsdf.reflectance = ReadColor(ctx, reader, "reflectance", Rgb(0.5f));
        break;
    case BsdfType::TwoSided: {
        const std::vector<const ChildNode*> nested = reader.TakeChildren(NodeKind::Bsdf);
        if (nested.empty() || nested.size() > 2) {
            reader.Fail("<bsdf type=\"twosided\"> needs one or two nested BSDFs, found "
                        + std::to_string(nested.size()));
        }
        for (const ChildNode* c : nested) {
            if (c->node->type == "twosided") {
                throw SceneError(c->where, "a twosided BSDF cannot contain another one");
            }
        }
        bsdf.front = ReadBsdf(ctx, *nested[0]->node);
        bsdf.back = nested.size() == 2 ? ReadBsdf(ctx, *nested[1]->node) : bsdf.front;
        break;
    }
    case BsdfType::Conductor:
    case BsdfType::RoughConductor:
        ReadConductor(reader, bsdf);
        bsdf.specularReflectance = ReadColor(ctx, reader, "specular_reflectance", Rgb(1));
        if (bsdf.type == BsdfType::RoughConductor) {
            ReadMicrofacet(reader, bsdf, true);
        }
        break;
    case BsdfType::Dielectric:
    case BsdfType::RoughDielectric:
        bsdf.intIor = ReadIor(reader, "int_ior", 1.5046f);
        bsdf.extIor = ReadIor(reader, "ext_ior", 1.000277f);
        bsdf.specularReflectance = ReadColor(ctx, reader, "specular_reflectance", Rgb(1));
        bsdf.specularTransmittance = ReadColor(ctx, reader, "specular_transmittance", Rgb(1));
        if (bsdf.type == BsdfType::RoughDielectric) {
            ReadMicrofacet(reader, bsdf, true);
        }
        break;
    case BsdfType::Plastic:
    case BsdfType::RoughPlastic:
        bsdf.intIor = ReadIor(reader, "int_ior", 1.49f);
        bsdf.extIor = ReadIor(reader, "ext_ior", 1.000277f);
        bsdf.diffuseReflectance = ReadColor(ctx, reader, "diffuse_reflectance", Rgb(0.5f));
        bsdf.specularReflectance = ReadColor(ctx, reader, "specular_reflectance", Rgb(1));
        bsdf.nonlinear = reader.Boolean("nonlinear", false);
        if (bsdf.type == BsdfType::RoughPlastic) {
            ReadMicrofacet(reader, bsdf, false);
        }
        break;
    }
    reader.Finish();
    ctx.scene.bsdfs.push_back(std::move(bsdf));
    const int index = static_cast<int>(ctx.scene.bsdfs.size()) - 1;
    ctx.bsdfIndex.emplace(&node, index);
    return index;
}

int ReadTexture(LoaderContext& ctx, const SceneNode& node) {
    if (const auto it = ctx.textureIndex.find(&node); it != ctx.textureIndex.end()) {
        return it->second;
    }
    NodeReader reader(node, ctx.scene.warnings);
    TextureDesc texture;
    texture.where = node.where;
    texture.toUv = reader.TransformProperty("to_uv");
    // Mitsuba 0.5 spelled the uv transform as offsets and scales.
    const Vec2f offset{reader.Float("uoffset", 0), reader.Float("voffset", 0)};
    const Vec2f scale{reader.Float("uscale", 1), reader.Float("vscale", 1)};
    if (offset != Vec2f{0, 0} || scale != Vec2f{1, 1}) {
        if (scale.x == 0 || scale.y == 0) {
            reader.Fail("texture uv scale must be non-zero");
        }
        texture.toUv = Transform::Translate({offset.x, offset.y, 0})
                       * Transform::Scale({scale.x, scale.y, 1}) * texture.toUv;
    }
    if (node.type == "bitmap") {
        texture.type = TextureDesc::Type::Bitmap;
        texture.filename = ReadFileParameter(reader, "filename", "texture image");
        texture.raw = reader.Boolean("raw", false);
        const std::string filter = reader.String("filter_type", "bilinear");
        if (filter == "nearest") {
            texture.nearestFilter = true;
        } else if (filter != "bilinear" && filter != "trilinear" && filter != "ewa") {
            reader.FailAtParameter("filter_type", "unknown filter_type \"" + filter
                                                      + "\" (expected bilinear or nearest)");
        }
        texture.wrapMode = reader.String("wrap_mode", "repeat");
        if (texture.wrapMode != "repeat" && texture.wrapMode != "mirror"
            && texture.wrapMode != "clamp") {
            reader.FailAtParameter("wrap_mode", "unknown wrap_mode \"" + texture.wrapMode
                                                    + "\" (expected repeat, mirror or clamp)");
        }
    } else if (node.type == "checkerboard") {
        texture.type = TextureDesc::Type::Checkerboard;
        texture.color0 = reader.Color("color0", Rgb(0.4f));
        texture.color1 = reader.Color("color1", Rgb(0.2f));
    } else {
        reader.Fail("unknown texture plugin \"" + node.type
                    + "\" (supported: bitmap, checkerboard)");
    }
    reader.Finish();
    ctx.scene.textures.push_back(std::move(texture));
    const int index = static_cast<int>(ctx.scene.textures.size()) - 1;
    ctx.textureIndex.emplace(&node, index);
    return index;
}

} // namespace aether::rt
