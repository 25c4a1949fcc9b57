#include "driver/render_host/host_error.h"
#include "driver/render_host/integrator_parameters.h"
#include "scene/scene_loader.h"

#include <catch2/catch.hpp>

#include <string>

using namespace aether;
using driver::ReadIntegratorParameters;

namespace {

using Info = rt::IntegratorParameterInfo;

const Info kParameters[] = {
    {"max_depth", Info::Type::Int, 5},
    {"rr_start", Info::Type::Float, 0.5},
    {"hide_emitters", Info::Type::Bool, 0},
};
// Only the name and the parameters are read.
const rt::IntegratorPlugin kPlugin = {
    rt::kIntegratorAbiVersion, "path", 3, kParameters, false, nullptr, nullptr, nullptr};

rt::IntegratorDesc Integrator(const std::string& xml) {
    return rt::LoadSceneDescriptionFromString("<scene version=\"3.0.0\">\n" + xml + "</scene>",
                                              "scene.xml")
        .integrator;
}

std::vector<double> Read(const std::string& xml, std::optional<int> maxDepth = {}) {
    std::vector<std::string> warnings;
    const std::vector<double> values =
        ReadIntegratorParameters(kPlugin, Integrator(xml), maxDepth, warnings);
    CHECK(warnings.empty());
    return values;
}

} // namespace

TEST_CASE("integrator parameters come from the scene, else their defaults", "[render_host]") {
    CHECK(Read("") == std::vector<double>{5, 0.5, 0});
    CHECK(Read("<integrator type=\"path\"><integer name=\"max_depth\" value=\"-1\"/>"
               "<boolean name=\"hide_emitters\" value=\"true\"/></integrator>\n")
          == std::vector<double>{-1, 0.5, 1});
}

TEST_CASE("the command line's --max-depth overrides the scene's max_depth", "[render_host]") {
    CHECK(Read("<integrator type=\"path\"><integer name=\"max_depth\" value=\"3\"/></integrator>\n",
               7)
          == std::vector<double>{7, 0.5, 0});
    CHECK(Read("", 2) == std::vector<double>{2, 0.5, 0});
    const rt::IntegratorPlugin noDepth = {
        rt::kIntegratorAbiVersion, "path", 1, kParameters + 1, false, nullptr, nullptr, nullptr};
    std::vector<std::string> warnings;
    CHECK_THROWS_AS(ReadIntegratorParameters(noDepth, Integrator(""), 3, warnings),
                    driver::HostError);
}

TEST_CASE("a misspelt or invalid integrator parameter is an error at its line", "[render_host]") {
    CHECK_THROWS_WITH(Read("<integrator type=\"path\">\n<integer name=\"max_dpeth\" value=\"3\"/>"
                           "</integrator>\n"),
                      Catch::StartsWith("scene.xml:3: error:") && Catch::Contains("max_dpeth"));
    CHECK_THROWS_WITH(Read("<integrator type=\"path\">\n<integer name=\"max_depth\" value=\"-2\"/>"
                           "</integrator>\n"),
                      Catch::StartsWith("scene.xml:3: error:"));
    CHECK_THROWS_WITH(Read("<integrator type=\"path\">\n<float name=\"hide_emitters\" "
                           "value=\"1\"/></integrator>\n"),
                      Catch::StartsWith("scene.xml:3: error:"));
}

TEST_CASE("the parameters of another integrator are not read, with a warning", "[render_host]") {
    std::vector<std::string> warnings;
    const std::vector<double> values = ReadIntegratorParameters(
        kPlugin,
        Integrator("<integrator type=\"volpath\"><integer name=\"rr_depth\" value=\"3\"/>"
                   "</integrator>\n"),
        std::nullopt, warnings);
    CHECK(values == std::vector<double>{5, 0.5, 0});
    REQUIRE(warnings.size() == 1);
    CHECK(warnings[0]
          == "scene.xml:2: warning: the scene's integrator is 'volpath', not 'path': its "
             "parameters are not used");
}
