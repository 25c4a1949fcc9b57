// Bad scene input: every case must end in a SceneError naming the line that caused it, never in
// a crash, an abort or a silently ignored setting.
#include "scene/scene_loader.h"

#include <catch2/catch.hpp>

#include <fstream>
#include <iterator>
#include <string>

using namespace aether::rt;

namespace {

const std::string kFile = std::string(AETHER_TEST_DATA_DIR) + "/scene/inline.xml";

// The scene element is line 1; `body` starts on line 2.
void CheckError(const std::string& body, int line, const std::string& fragment,
                const std::string& version = "3.0.0") {
    const std::string xml = "<scene version=\"" + version + "\">\n" + body + "\n</scene>\n";
    try {
        LoadSceneDescriptionFromString(xml, kFile);
        FAIL("no error for: " << body);
    } catch (const SceneError& e) {
        CHECK(e.Where().file == kFile);
        CHECK(e.Where().line == line);
        CHECK_THAT(e.Message(), Catch::Contains(fragment));
        CHECK_THAT(std::string(e.what()), Catch::StartsWith(kFile + ":" + std::to_string(line)));
    }
}

} // namespace

TEST_CASE("malformed XML reports the line of the fault", "[scene][errors]") {
    CheckError("<shape type=\"cube\">\n<bsdf type=\"diffuse\">\n</shape>", 4, "malformed XML");
}

TEST_CASE("the root element must be <scene>", "[scene][errors]") {
    CHECK_THROWS_WITH(LoadSceneDescriptionFromString("<shape type=\"cube\"/>", kFile),
                      Catch::Contains("inline.xml:1") && Catch::Contains("root element"));
}

TEST_CASE("a scene without a version is refused", "[scene][errors]") {
    CHECK_THROWS_WITH(LoadSceneDescriptionFromString("<scene>\n</scene>", kFile),
                      Catch::Contains("needs a version"));
}

TEST_CASE("a malformed version is refused", "[scene][errors]") {
    CHECK_THROWS_AS(LoadSceneDescriptionFromString("<scene version=\"three\"/>", kFile),
                    SceneError);
}

TEST_CASE("unknown elements are errors", "[scene][errors]") {
    CheckError("<shape type=\"cube\">\n  <colour name=\"x\" value=\"1\"/>\n</shape>", 3,
               "unknown element <colour>");
}

TEST_CASE("unknown attributes are errors", "[scene][errors]") {
    CheckError("<shape type=\"sphere\">\n<float name=\"radius\" valeu=\"1\"/></shape>", 3,
               "unexpected attribute 'valeu'");
}

TEST_CASE("a property without its value is an error", "[scene][errors]") {
    CheckError("<shape type=\"sphere\"><float name=\"radius\"/></shape>", 2,
               "needs a 'value' attribute");
}

TEST_CASE("a float that is not a number is an error", "[scene][errors]") {
    CheckError("<shape type=\"sphere\"><float name=\"radius\" value=\"one\"/></shape>", 2,
               "cannot read \"one\" as a number");
}

TEST_CASE("an integer with a fraction is an error", "[scene][errors]") {
    CheckError("<sensor type=\"perspective\"><sampler type=\"independent\">\n"
               "<integer name=\"sample_count\" value=\"3.5\"/></sampler></sensor>",
               3, "as an integer");
}

TEST_CASE("a boolean must be true or false", "[scene][errors]") {
    CheckError("<shape type=\"cube\"><boolean name=\"flip_normals\" value=\"yes\"/></shape>", 2,
               "as a boolean");
}

TEST_CASE("a point needs three components", "[scene][errors]") {
    CheckError("<shape type=\"sphere\">\n\n<point name=\"center\" value=\"1, 2\"/></shape>", 4,
               "expected 3 components");
}

TEST_CASE("an undefined $parameter is an error", "[scene][errors]") {
    CheckError("<shape type=\"sphere\"><float name=\"radius\" value=\"$r\"/></shape>", 2,
               "undefined parameter $r");
}

TEST_CASE("a reference to an undefined id is an error", "[scene][errors]") {
    CheckError("<shape type=\"cube\">\n<ref id=\"nothing\"/></shape>", 3,
               "undefined id \"nothing\"");
}

TEST_CASE("an id used twice is an error naming the first use", "[scene][errors]") {
    CheckError("<bsdf type=\"diffuse\" id=\"a\"/>\n<bsdf type=\"diffuse\" id=\"a\"/>", 3,
               "inline.xml:2");
}

TEST_CASE("a parameter given twice is an error", "[scene][errors]") {
    CheckError("<shape type=\"sphere\"><float name=\"radius\" value=\"1\"/>\n"
               "<float name=\"radius\" value=\"2\"/></shape>",
               3, "already given at line 2");
}

TEST_CASE("a missing include file reports its path", "[scene][errors]") {
    CheckError("<include filename=\"absent.xml\"/>", 2, "absent.xml");
}

TEST_CASE("a file that includes itself is stopped", "[scene][errors]") {
    CHECK_THROWS_WITH(
        LoadSceneDescription(std::string(AETHER_TEST_DATA_DIR) + "/scene/self_include.xml"),
        Catch::Contains("self_include.xml:2") && Catch::Contains("nest deeper"));
}

TEST_CASE("unknown transform operations are errors", "[scene][errors]") {
    CheckError("<shape type=\"cube\"><transform name=\"to_world\">\n<shear x=\"1\"/>"
               "</transform></shape>",
               3, "unknown transform <shear>");
}

TEST_CASE("a rotation about a zero axis is an error", "[scene][errors]") {
    CheckError("<shape type=\"cube\"><transform name=\"to_world\">\n<rotate angle=\"5\"/>"
               "</transform></shape>",
               3, "non-zero axis");
}

TEST_CASE("a singular or short matrix is an error", "[scene][errors]") {
    CheckError("<shape type=\"cube\"><transform name=\"to_world\">\n"
               "<matrix value=\"1 0 0 0 0 0 0 0 0 0 1 0 0 0 0 1\"/></transform></shape>",
               3, "singular");
    CheckError("<shape type=\"cube\"><transform name=\"to_world\">\n"
               "<matrix value=\"1 0 0 0 1\"/></transform></shape>",
               3, "16 (4x4) or 9 (3x3) values, found 5");
}

TEST_CASE("a degenerate lookat is an error", "[scene][errors]") {
    CheckError("<sensor type=\"perspective\"><transform name=\"to_world\">\n"
               "<lookat origin=\"0,0,0\" target=\"0,1,0\" up=\"0,1,0\"/></transform></sensor>",
               3, "degenerate");
}

TEST_CASE("malformed and unordered spectra are errors", "[scene][errors]") {
    CheckError("<bsdf type=\"diffuse\">\n<spectrum name=\"reflectance\" value=\"400-0.5\"/></bsdf>",
               3, "cannot read");
    CheckError("<bsdf type=\"diffuse\">\n<spectrum name=\"reflectance\" value=\"500:1, 400:1\"/>"
               "</bsdf>",
               3, "must increase");
}

TEST_CASE("unknown shape plugins are errors", "[scene][errors]") {
    CheckError("<shape type=\"teapot\"/>", 2, "unknown shape plugin \"teapot\"");
}

TEST_CASE("unknown BSDF plugins are errors", "[scene][errors]") {
    CheckError("<shape type=\"cube\">\n<bsdf type=\"velvet\"/></shape>", 3,
               "unknown BSDF plugin \"velvet\"");
}

TEST_CASE("unknown emitter plugins are errors", "[scene][errors]") {
    CheckError("<emitter type=\"sun\"/>", 2, "unknown emitter plugin");
}

TEST_CASE("an unused parameter is an error at its line", "[scene][errors]") {
    CheckError("<bsdf type=\"diffuse\">\n<float name=\"roughness\" value=\"0.2\"/></bsdf>", 3,
               "unused parameter 'roughness' in <bsdf type=\"diffuse\"> (its parameters: "
               "reflectance)");
}

TEST_CASE("a parameter of the wrong type is an error", "[scene][errors]") {
    CheckError("<shape type=\"sphere\">\n<string name=\"radius\" value=\"big\"/></shape>", 3,
               "must be a float, not string");
}

TEST_CASE("out-of-range values are errors", "[scene][errors]") {
    CheckError("<shape type=\"sphere\">\n<float name=\"radius\" value=\"-1\"/></shape>", 3,
               "must be > 0");
    CheckError("<sensor type=\"perspective\">\n<float name=\"fov\" value=\"200\"/></sensor>", 3,
               "fov must lie in (0, 180)");
    CheckError("<sensor type=\"perspective\"><film type=\"hdrfilm\">\n"
               "<integer name=\"width\" value=\"0\"/></film></sensor>",
               3, "positive integer");
    CheckError("<sensor type=\"perspective\"><float name=\"near_clip\" value=\"10\"/>\n"
               "<float name=\"far_clip\" value=\"1\"/></sensor>",
               3, "far_clip must exceed near_clip");
    // The default far_clip (10^4) is the one at fault here: reported at the sensor.
    CheckError("<sensor type=\"perspective\">\n<float name=\"near_clip\" value=\"1e5\"/>"
               "</sensor>",
               2, "far_clip must exceed near_clip");
    CheckError("<sensor type=\"perspective\"><film type=\"hdrfilm\">\n"
               "<integer name=\"width\" value=\"65536\"/><integer name=\"height\" "
               "value=\"65536\"/></film></sensor>",
               2, "too large");
}

TEST_CASE("a missing mesh reports its path and the XML line", "[scene][errors]") {
    CheckError("<shape type=\"obj\">\n\n<string name=\"filename\" value=\"meshes/gone.obj\"/>\n"
               "</shape>",
               4, "meshes/gone.obj");
}

TEST_CASE("a mesh shape without a filename is an error", "[scene][errors]") {
    CheckError("<shape type=\"ply\"/>", 2, "needs a 'filename' parameter");
}

TEST_CASE("area emitters must be nested in a shape, others must not", "[scene][errors]") {
    CheckError("<emitter type=\"area\"/>", 2, "must be nested in the <shape>");
    CheckError("<shape type=\"cube\">\n<emitter type=\"point\"/></shape>", 3,
               "only an area emitter");
}

TEST_CASE("twosided needs one or two BSDFs", "[scene][errors]") {
    CheckError("<bsdf type=\"twosided\"/>", 2, "found 0");
    CheckError("<bsdf type=\"twosided\"><bsdf type=\"diffuse\"/><bsdf type=\"diffuse\"/>\n"
               "<bsdf type=\"diffuse\"/></bsdf>",
               2, "found 3");
}

TEST_CASE("a shape takes one BSDF and one emitter", "[scene][errors]") {
    CheckError("<shape type=\"cube\"><bsdf type=\"diffuse\"/>\n<bsdf type=\"diffuse\"/></shape>", 3,
               "at most one BSDF");
    CheckError("<shape type=\"cube\"><emitter type=\"area\"/>\n<emitter type=\"area\"/></shape>", 3,
               "at most one <emitter>");
}

TEST_CASE("unknown named materials are errors listing the known ones", "[scene][errors]") {
    CheckError("<bsdf type=\"dielectric\">\n<string name=\"int_ior\" value=\"unobtainium\"/>"
               "</bsdf>",
               3, "known: vacuum");
    CheckError("<bsdf type=\"conductor\">\n<string name=\"material\" value=\"Xx\"/></bsdf>", 3,
               "unknown conductor \"Xx\"");
    CheckError("<bsdf type=\"conductor\"><rgb name=\"eta\" value=\"1\"/></bsdf>", 2,
               "needs both 'eta' and 'k'");
}

TEST_CASE("unknown microfacet distributions are errors", "[scene][errors]") {
    CheckError("<bsdf type=\"roughplastic\">\n<string name=\"distribution\" value=\"phong\"/>"
               "</bsdf>",
               3, "unknown microfacet distribution");
}

TEST_CASE("unsupported filters and samplers are errors", "[scene][errors]") {
    CheckError("<sensor type=\"perspective\"><film type=\"hdrfilm\">\n"
               "<rfilter type=\"mitchell\"/></film></sensor>",
               3, "unknown reconstruction filter");
    CheckError("<sensor type=\"perspective\">\n<sampler type=\"sobol\"/></sensor>", 3,
               "unknown sampler plugin \"sobol\"");
    CheckError("<sensor type=\"perspective\">\n<string name=\"fov_axis\" value=\"z\"/></sensor>", 3,
               "unknown fov_axis");
}

TEST_CASE("objects in the wrong place are errors", "[scene][errors]") {
    CheckError("<film type=\"hdrfilm\"/>", 2, "belongs inside a <sensor>");
    CheckError("<integrator type=\"path\"/>\n<integrator type=\"path\"/>", 3,
               "at most one <integrator>");
    CheckError("<sensor type=\"perspective\"><film type=\"hdrfilm\"/>\n<film type=\"hdrfilm\"/>"
               "</sensor>",
               3, "at most one <film>");
    CheckError("<shape type=\"cube\">\n<sensor type=\"perspective\"/></shape>", 3,
               "unexpected <sensor");
}

TEST_CASE("a texture slot holding another kind of object is an error", "[scene][errors]") {
    CheckError("<bsdf type=\"diffuse\">\n<bsdf type=\"diffuse\" name=\"reflectance\"/></bsdf>", 3,
               "must be a colour or a <texture>");
}

TEST_CASE("text inside an element is an error", "[scene][errors]") {
    CheckError("<shape type=\"cube\">\nradius 2\n</shape>", 2, "unexpected text");
}

TEST_CASE("missing texture and environment images report their path", "[scene][errors]") {
    CheckError("<emitter type=\"envmap\">\n<string name=\"filename\" value=\"sky.exr\"/>"
               "</emitter>",
               3, "sky.exr");
    CheckError("<bsdf type=\"diffuse\"><texture type=\"bitmap\" name=\"reflectance\">\n"
               "<string name=\"filename\" value=\"wood.png\"/></texture></bsdf>",
               3, "wood.png");
}

TEST_CASE("a missing spectrum file reports its path", "[scene][errors]") {
    CheckError("<bsdf type=\"diffuse\">\n<spectrum name=\"reflectance\" filename=\"no.spd\"/>"
               "</bsdf>",
               3, "no.spd");
}

TEST_CASE("camelCase names in a 3.x scene are not upgraded and so are unused", "[scene][errors]") {
    CheckError("<shape type=\"cube\">\n<boolean name=\"flipNormals\" value=\"true\"/></shape>", 3,
               "unused parameter 'flipNormals'");
}

TEST_CASE("Mitsuba 0.5 settings are errors in a 3.x scene", "[scene][errors]") {
    CheckError("<sensor type=\"perspective\"><film type=\"ldrfilm\">\n"
               "<float name=\"gamma\" value=\"2.2\"/></film></sensor>",
               3, "unused parameter 'gamma'");
}

TEST_CASE("a scene file that does not exist is an error", "[scene][errors]") {
    CHECK_THROWS_WITH(LoadSceneDescription("/nonexistent/scene.xml"),
                      Catch::Contains("/nonexistent/scene.xml") && Catch::Contains("cannot open"));
}

TEST_CASE("every truncation of a scene file loads or fails with a SceneError", "[scene][errors]") {
    const std::string path = std::string(AETHER_TEST_DATA_DIR) + "/yotsuba/veach_mi/mi.xml";
    std::ifstream in(path);
    const std::string xml((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    REQUIRE(xml.size() > 1000);
    int errors = 0;
    for (size_t length = 0; length < xml.size(); length += 7) {
        try {
            LoadSceneDescriptionFromString(xml.substr(0, length), path);
        } catch (const SceneError& e) {
            ++errors;
            CHECK(e.Where().file == path);
        }
    }
    // Only the complete document (and none of its prefixes) is well-formed XML.
    CHECK(errors == static_cast<int>((xml.size() + 6) / 7));
}
