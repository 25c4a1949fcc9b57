#include "bsdf/material.h"
#include "scene/scene_error.h"
#include "scene/scene_loader.h"
#include "support/allocation_count.h"
#include "texture/texture.h"

#include <catch2/catch.hpp>

#include <numbers>
#include <string>

using namespace aether::rt;

namespace {

// Mitsuba's checkerboard: color0 where both uv fractions are on the same side of 1/2.
const std::string kChecks = R"(<texture type="checkerboard" name="NAME">
        <rgb name="color0" value="0.8, 0.1, 0.2"/><rgb name="color1" value="0.1, 0.3, 0.6"/>
    </texture>)";
const Rgb kColor0(0.8f, 0.1f, 0.2f), kColor1(0.1f, 0.3f, 0.6f);
const Vec2f kUv0{0.25f, 0.25f}, kUv1{0.75f, 0.25f};

std::string Checks(const std::string& name) {
    std::string xml = kChecks;
    return xml.replace(xml.find("NAME"), 4, name);
}

SceneDescription Load(const std::string& body) {
    return LoadSceneDescriptionFromString("<scene version=\"3.0.0\">" + body + "</scene>",
                                          "inline.xml");
}

const Vec3f kWo = Normalize(Vec3f{0.3f, -0.2f, 0.9f}), kWi = Normalize(Vec3f{-0.4f, 0.1f, 0.8f});

void CheckRgb(Rgb a, Rgb b) {
    CHECK(a.r == Approx(b.r).epsilon(1e-6));
    CHECK(a.g == Approx(b.g).epsilon(1e-6));
    CHECK(a.b == Approx(b.b).epsilon(1e-6));
}

} // namespace

TEST_CASE("a textured diffuse reflectance follows the texture at the hit's uv", "[bsdf]") {
    const SceneDescription scene =
        Load("<bsdf type=\"diffuse\">" + Checks("reflectance") + "</bsdf>");
    const std::vector<Texture> textures = BuildTextures(scene);
    const Material material = BuildMaterial(scene, 0, textures);
    CHECK(material.Textured());
    CheckRgb(material.Eval(kWo, kWi, kUv0), kColor0 * std::numbers::inv_pi_v<float>);
    CheckRgb(material.Eval(kWo, kWi, kUv1), kColor1 * std::numbers::inv_pi_v<float>);
    // Without a uv there is no value to give: the plain BSDF path still refuses it.
    CHECK_THROWS_WITH(BuildBsdf(scene, 0), Catch::Contains("textured 'reflectance' needs the"));
}

TEST_CASE("textured plastics and conductors equal their constant counterparts", "[bsdf]") {
    // Each textured material at uv0 must evaluate exactly as the same material with color0
    // given inline: the same code with the same numbers.
    const std::string rgb0 = "\"0.8, 0.1, 0.2\"";
    const std::pair<std::string, std::string> cases[] = {
        {"<bsdf type=\"roughplastic\"><float name=\"alpha\" value=\"0.3\"/>"
             + Checks("diffuse_reflectance") + "</bsdf>",
         "<bsdf type=\"roughplastic\"><float name=\"alpha\" value=\"0.3\"/>"
         "<rgb name=\"diffuse_reflectance\" value="
             + rgb0 + "/></bsdf>"},
        {"<bsdf type=\"roughplastic\">" + Checks("specular_reflectance") + "</bsdf>",
         "<bsdf type=\"roughplastic\"><rgb name=\"specular_reflectance\" value=" + rgb0
             + "/></bsdf>"},
        {"<bsdf type=\"plastic\">" + Checks("diffuse_reflectance") + "</bsdf>",
         "<bsdf type=\"plastic\"><rgb name=\"diffuse_reflectance\" value=" + rgb0 + "/></bsdf>"},
        {"<bsdf type=\"roughconductor\"><string name=\"material\" value=\"Au\"/>"
             + Checks("specular_reflectance") + "</bsdf>",
         "<bsdf type=\"roughconductor\"><string name=\"material\" value=\"Au\"/>"
         "<rgb name=\"specular_reflectance\" value="
             + rgb0 + "/></bsdf>"},
        {"<bsdf type=\"roughdielectric\">" + Checks("specular_transmittance") + "</bsdf>",
         "<bsdf type=\"roughdielectric\"><rgb name=\"specular_transmittance\" value=" + rgb0
             + "/></bsdf>"},
    };
    for (const auto& [textured, constant] : cases) {
        INFO(textured);
        const SceneDescription scene = Load(textured);
        const std::vector<Texture> textures = BuildTextures(scene);
        const Material material = BuildMaterial(scene, 0, textures);
        const Bsdf reference = BuildBsdf(Load(constant), 0);
        // Through the dielectric: near the refracted direction of wo (eta 1.5).
        const Vec3f wi = textured.find("dielectric") != std::string::npos
                             ? Normalize(Vec3f{-0.2f, 0.13f, -0.97f})
                             : kWi;
        REQUIRE(reference.Eval(kWo, wi) != Rgb(0));
        CHECK(material.Eval(kWo, wi, kUv0) == reference.Eval(kWo, wi));
        CHECK(material.Eval(kWo, wi, kUv1) != reference.Eval(kWo, wi));
    }
}

TEST_CASE("a twosided material textures each side separately", "[bsdf]") {
    const SceneDescription scene =
        Load("<bsdf type=\"twosided\"><bsdf type=\"diffuse\"><rgb name=\"reflectance\" "
             "value=\"0.5\"/></bsdf><bsdf type=\"diffuse\">"
             + Checks("reflectance") + "</bsdf></bsdf>");
    const std::vector<Texture> textures = BuildTextures(scene);
    const Material material =
        BuildMaterial(scene, static_cast<int>(scene.bsdfs.size()) - 1, textures);
    const Vec3f below{kWo.x, kWo.y, -kWo.z}, belowI{kWi.x, kWi.y, -kWi.z};
    CheckRgb(material.Eval(kWo, kWi, kUv1), Rgb(0.5f) * std::numbers::inv_pi_v<float>);
    CheckRgb(material.Eval(below, belowI, kUv0), kColor0 * std::numbers::inv_pi_v<float>);
    CheckRgb(material.Eval(below, belowI, kUv1), kColor1 * std::numbers::inv_pi_v<float>);
}

TEST_CASE("untextured materials evaluate as their BSDF and lookups allocate nothing", "[bsdf]") {
    const SceneDescription scene =
        Load("<bsdf type=\"roughplastic\"><rgb name=\"diffuse_reflectance\" value=\"0.3\"/></bsdf>"
             "<bsdf type=\"roughplastic\">"
             + Checks("diffuse_reflectance") + "</bsdf>");
    const std::vector<Texture> textures = BuildTextures(scene);
    const std::vector<Material> materials = BuildMaterials(scene, textures);
    CHECK_FALSE(materials[0].Textured());
    CHECK(materials[0].Eval(kWo, kWi, kUv0) == BuildBsdf(scene, 0).Eval(kWo, kWi));
    const long long before = AllocationCount();
    Rgb sum(0);
    for (int i = 0; i < 100; ++i) {
        const Vec2f uv{0.01f * static_cast<float>(i), 0.3f};
        sum += materials[1].Eval(kWo, kWi, uv) + materials[0].Eval(kWo, kWi, uv);
    }
    CHECK(AllocationCount() == before);
    CHECK(sum.r > 0);
}
