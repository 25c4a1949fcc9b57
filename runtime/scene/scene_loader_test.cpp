#include "scene/scene_loader.h"

#include <catch2/catch.hpp>

#include <string>

using namespace aether::rt;

namespace {

// In-memory scenes are named as if they lay in tests/data/scene/, so relative paths resolve.
const std::string kFile = std::string(AETHER_TEST_DATA_DIR) + "/scene/inline.xml";

SceneDescription Load(const std::string& body, const std::string& version = "3.0.0",
                      const SceneParameters& params = {}) {
    return LoadSceneDescriptionFromString(
        "<scene version=\"" + version + "\">\n" + body + "</scene>\n", kFile, params);
}

void CheckNear(Vec3f a, Vec3f b) {
    CHECK(a.x == Approx(b.x).margin(1e-5));
    CHECK(a.y == Approx(b.y).margin(1e-5));
    CHECK(a.z == Approx(b.z).margin(1e-5));
}

} // namespace

TEST_CASE("an empty scene has defaults and no objects", "[scene]") {
    const SceneDescription s = Load("");
    CHECK(s.sensors.empty());
    CHECK(s.shapes.empty());
    CHECK(s.integrator.node == nullptr);
    CHECK(s.warnings.empty());
}

TEST_CASE("sensor, film, filter and sampler parameters are read", "[scene]") {
    const SceneDescription s = Load(R"(
<sensor type="perspective">
    <float name="fov" value="39.3077"/>
    <string name="fov_axis" value="smaller"/>
    <float name="near_clip" value="0.001"/>
    <float name="far_clip" value="100"/>
    <transform name="to_world"><lookat origin="0, 0, 3.9" target="0, 0, 0" up="0, 1, 0"/></transform>
    <sampler type="independent"><integer name="sample_count" value="64"/></sampler>
    <film type="hdrfilm">
        <integer name="width" value="256"/><integer name="height" value="128"/>
        <string name="component_format" value="float32"/>
        <rfilter type="box"/>
    </film>
</sensor>)");
    REQUIRE(s.sensors.size() == 1);
    const SensorDesc& c = s.sensors[0];
    CHECK(c.fov == Approx(39.3077f));
    CHECK(c.fovAxis == FovAxis::Smaller);
    CHECK(c.nearClip == Approx(0.001f));
    CHECK(c.farClip == Approx(100));
    CheckNear(c.toWorld.ApplyPoint({0, 0, 0}), {0, 0, 3.9f});
    CHECK(c.sampler.sampleCount == 64);
    CHECK(c.film.width == 256);
    CHECK(c.film.height == 128);
    CHECK(c.film.componentFormat == "float32");
    CHECK(c.film.filter == FilmDesc::Filter::Box);
}

TEST_CASE("omitted film and sampler take Mitsuba's defaults", "[scene]") {
    const SceneDescription s = Load(R"(<sensor type="thinlens">
    <float name="aperture_radius" value="0.1"/><float name="focus_distance" value="5"/>
</sensor>)");
    REQUIRE(s.sensors.size() == 1);
    CHECK(s.sensors[0].type == SensorDesc::Type::ThinLens);
    CHECK(s.sensors[0].apertureRadius == Approx(0.1f));
    CHECK(s.sensors[0].focusDistance == Approx(5));
    CHECK(s.sensors[0].film.width == 768);
    CHECK(s.sensors[0].film.height == 576);
    CHECK(s.sensors[0].film.filter == FilmDesc::Filter::Gaussian);
    CHECK(s.sensors[0].sampler.sampleCount == 4);
}

TEST_CASE("transforms apply their operations in document order", "[scene]") {
    const SceneDescription s = Load(R"(<shape type="rectangle">
    <transform name="to_world">
        <scale value="2"/>
        <rotate y="1" angle="90"/>
        <translate x="1" y="2" z="3"/>
    </transform>
</shape>)");
    REQUIRE(s.shapes.size() == 1);
    // (1,0,0) -> scale (2,0,0) -> rotate about y by 90 deg (0,0,-2) -> translate (1,2,1).
    CheckNear(s.shapes[0].toWorld.ApplyPoint({1, 0, 0}), {1, 2, 1});
}

TEST_CASE("a 4x4 matrix is read row by row", "[scene]") {
    const SceneDescription s = Load(R"(<shape type="cube">
    <transform name="to_world"><matrix value="1 0 0 5  0 1 0 6  0 0 1 7  0 0 0 1"/></transform>
</shape>)");
    CheckNear(s.shapes[0].toWorld.ApplyPoint({0, 0, 0}), {5, 6, 7});
}

TEST_CASE("defaults and parameters substitute $names, parameters winning", "[scene]") {
    const std::string body = R"(<default name="spp" value="16"/>
<default name="res" value="32"/>
<sensor type="perspective">
    <sampler type="independent"><integer name="sample_count" value="$spp"/></sampler>
    <film type="hdrfilm"><integer name="width" value="$res"/><integer name="height" value="$res"/></film>
</sensor>)";
    const SceneDescription a = Load(body);
    CHECK(a.sensors[0].sampler.sampleCount == 16);
    CHECK(a.sensors[0].film.width == 32);
    const SceneDescription b = Load(body, "3.0.0", {{"spp", "128"}});
    CHECK(b.sensors[0].sampler.sampleCount == 128);
}

TEST_CASE("include merges a file's objects, and refs share one BSDF", "[scene]") {
    const SceneDescription s = Load(R"(<include filename="included.xml"/>
<shape type="rectangle"><ref id="included_white"/></shape>
<shape type="cube"><ref id="included_white"/></shape>)");
    REQUIRE(s.shapes.size() == 2);
    CHECK(s.shapes[0].bsdf == s.shapes[1].bsdf);
    CHECK(s.bsdfs.size() == 1);
    CHECK(s.bsdfs[0].reflectance.value == Rgb(0.8f));
    CHECK(s.bsdfs[0].id == "included_white");
}

TEST_CASE("an alias names the same object twice", "[scene]") {
    const SceneDescription s = Load(R"(<bsdf type="diffuse" id="a"/>
<alias id="a" as="b"/>
<shape type="disk"><ref id="b"/></shape>)");
    CHECK(s.bsdfs.size() == 1);
    CHECK(s.shapes[0].bsdf == 0);
}

TEST_CASE("the 0.5 dialect's camelCase names are upgraded", "[scene]") {
    SceneDescription s =
        Load(R"(<integrator type="path"><integer name="maxDepth" value="3"/></integrator>
<sensor type="perspective">
    <float name="nearClip" value="1"/><string name="fovAxis" value="y"/>
    <transform name="toWorld"><lookAt origin="0, 0, 5" target="0, 0, 0" up="0, 1, 0"/></transform>
</sensor>
<shape type="obj">
    <string name="filename" value="quad.obj"/>
    <boolean name="faceNormals" value="true"/>
    <bsdf type="diffuse"><rgb name="diffuseReflectance" value="0.25 0.5 0.75"/></bsdf>
</shape>
<shape type="sphere"><bsdf type="roughplastic">
    <float name="intIOR" value="2"/><rgb name="diffuseReflectance" value="0.1"/>
    <spectrum name="specularReflectance" value="1"/>
</bsdf></shape>)",
             "0.5.0");
    NodeReader integrator(*s.integrator.node, s.warnings);
    CHECK(ReadMaxDepth(integrator) == 3);
    integrator.Finish();
    CHECK(s.sensors[0].nearClip == 1);
    CHECK(s.sensors[0].fovAxis == FovAxis::Y);
    CheckNear(s.sensors[0].toWorld.ApplyPoint({0, 0, 0}), {0, 0, 5});
    CHECK(s.shapes[0].faceNormals);
    CHECK(s.bsdfs[s.shapes[0].bsdf].reflectance.value == Rgb(0.25f, 0.5f, 0.75f));
    const BsdfDesc& plastic = s.bsdfs[s.shapes[1].bsdf];
    CHECK(plastic.type == BsdfDesc::Type::RoughPlastic);
    CHECK(plastic.intIor == 2);
    CHECK(plastic.diffuseReflectance.value == Rgb(0.1f));
}

TEST_CASE("Mitsuba 0.5 settings without effect load with a warning", "[scene]") {
    const SceneDescription s = Load(R"(<sensor type="perspective">
    <film type="ldrfilm"><float name="gamma" value="2.2"/><boolean name="banner" value="false"/></film>
</sensor>)",
                                    "0.5.0");
    REQUIRE(s.warnings.size() == 2);
    CHECK_THAT(s.warnings[0], Catch::Contains("inline.xml:3: warning: parameter 'gamma'"));
}

TEST_CASE("integrator parameters pass through and unread ones are still errors", "[scene]") {
    const SceneDescription s = Load(R"(<integrator type="mypath">
    <integer name="max_depth" value="8"/>
    <boolean name="hide_emitterz" value="true"/>
</integrator>)");
    CHECK(s.integrator.type == "mypath");
    std::vector<std::string> warnings;
    NodeReader reader(*s.integrator.node, warnings);
    CHECK(ReadMaxDepth(reader) == 8);
    CHECK_FALSE(reader.Boolean("hide_emitters", false));
    CHECK_THROWS_WITH(reader.Finish(),
                      Catch::Contains("inline.xml:4") && Catch::Contains("'hide_emitterz'"));
}

TEST_CASE("BSDF plugins read their parameters and presets", "[scene]") {
    const SceneDescription s = Load(R"(<bsdf type="roughconductor" id="gold">
    <string name="material" value="Au"/><float name="alpha_u" value="0.05"/>
    <float name="alpha_v" value="0.3"/><string name="distribution" value="ggx"/>
</bsdf>
<bsdf type="dielectric" id="water"><string name="int_ior" value="water"/></bsdf>
<bsdf type="roughdielectric" id="rough"><float name="alpha" value="0.2"/></bsdf>
<bsdf type="plastic" id="plastic"><boolean name="nonlinear" value="true"/></bsdf>
<bsdf type="conductor" id="custom"><rgb name="eta" value="0.2, 0.9, 1.1"/><rgb name="k" value="3.9, 2.4, 2.1"/></bsdf>
<bsdf type="twosided" id="two"><bsdf type="diffuse"/></bsdf>)");
    REQUIRE(s.bsdfs.size() == 7);
    const BsdfDesc& gold = s.bsdfs[0];
    CHECK(gold.type == BsdfDesc::Type::RoughConductor);
    CHECK(gold.alphaU == Approx(0.05f));
    CHECK(gold.alphaV == Approx(0.3f));
    CHECK(gold.distribution == MicrofacetType::Ggx);
    CHECK(gold.eta.b == Approx(1.44248f));
    CHECK(s.bsdfs[1].intIor == Approx(1.333f));
    CHECK(s.bsdfs[1].extIor == Approx(1.000277f));
    CHECK(s.bsdfs[2].intIor == Approx(1.5046f));
    CHECK(s.bsdfs[2].alphaU == Approx(0.2f));
    CHECK(s.bsdfs[3].intIor == Approx(1.49f));
    CHECK(s.bsdfs[3].nonlinear);
    CHECK(s.bsdfs[4].k.r == Approx(3.9f));
    const BsdfDesc& two = s.bsdfs[6];
    CHECK(two.type == BsdfDesc::Type::TwoSided);
    CHECK(two.front == 5);
    CHECK(two.back == 5);
}

TEST_CASE("textures bind to colour parameters, nested or by reference", "[scene]") {
    const SceneDescription s = Load(R"(<texture type="checkerboard" id="checks">
    <rgb name="color0" value="1, 0, 0"/>
    <transform name="to_uv"><scale x="4" y="4"/></transform>
</texture>
<bsdf type="diffuse" id="a"><ref name="reflectance" id="checks"/></bsdf>
<bsdf type="plastic" id="b">
    <texture type="checkerboard" name="diffuse_reflectance"/>
</bsdf>)");
    REQUIRE(s.textures.size() == 2);
    CHECK(s.textures[0].color0 == Rgb(1, 0, 0));
    CHECK(s.bsdfs[0].reflectance.texture == 0);
    CHECK(s.bsdfs[1].diffuseReflectance.texture == 1);
    CheckNear(s.textures[0].toUv.ApplyPoint({0.5f, 0.25f, 0}), {2, 1, 0});
}

TEST_CASE("emitters of every kind are read", "[scene]") {
    const SceneDescription s = Load(R"(<emitter type="point">
    <point name="position" value="1, 2, 3"/><rgb name="intensity" value="5"/>
</emitter>
<emitter type="constant"><rgb name="radiance" value="0.5"/></emitter>
<shape type="rectangle"><emitter type="area"><rgb name="radiance" value="1, 2, 3"/></emitter></shape>)");
    REQUIRE(s.emitters.size() == 3);
    CHECK(s.emitters[0].type == EmitterDesc::Type::Point);
    CHECK(s.emitters[0].position == Vec3f{1, 2, 3});
    CHECK(s.emitters[0].intensity == Rgb(5));
    CHECK(s.emitters[1].radiance == Rgb(0.5f));
    CHECK(s.emitters[2].type == EmitterDesc::Type::Area);
    CHECK(s.emitters[2].shape == 0);
    CHECK(s.shapes[0].emitter == 2);
}

TEST_CASE("spectra in scene files become RGB, from values and from files", "[scene]") {
    const SceneDescription s =
        Load(R"(<bsdf type="diffuse"><spectrum name="reflectance" value="0.5"/></bsdf>
<bsdf type="diffuse"><spectrum name="reflectance" value="400:0.5, 700:0.5"/></bsdf>
<bsdf type="diffuse"><spectrum name="reflectance" filename="flat.spd"/></bsdf>)");
    CHECK(s.bsdfs[0].reflectance.value == Rgb(0.5f));
    const Rgb sampled = s.bsdfs[1].reflectance.value;
    CHECK(sampled.Luminance() == Approx(0.5f).epsilon(0.03));
    CHECK(s.bsdfs[2].reflectance.value == sampled);
}
