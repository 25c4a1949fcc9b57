#include "scene/xml_values.h"

#include <catch2/catch.hpp>

using namespace aether::rt;

namespace {

const SourceLocation kWhere{"test.xml", 7};

} // namespace

TEST_CASE("0.x parameter names become Mitsuba 3's", "[scene]") {
    CHECK(CamelToSnake("maxDepth") == "max_depth");
    CHECK(CamelToSnake("toWorld") == "to_world");
    CHECK(CamelToSnake("intIOR") == "int_ior");
    CHECK(CamelToSnake("sampleCount") == "sample_count");
    CHECK(CamelToSnake("diffuseReflectance") == "diffuse_reflectance");
    CHECK(CamelToSnake("uoffset") == "uoffset");
    CHECK(CamelToSnake("already_snake") == "already_snake");
}

TEST_CASE("lists split on commas and whitespace", "[scene]") {
    CHECK(SplitList("1, 2,3  4\t5\n6") == std::vector<std::string>{"1", "2", "3", "4", "5", "6"});
    CHECK(SplitList("  ").empty());
    CHECK(ParseNumbers("0.5 -1e3, 2", kWhere, "x") == std::vector<double>{0.5, -1000, 2});
}

TEST_CASE("values are read whole or not at all", "[scene][errors]") {
    CHECK(ParseNumber(" 2.5 ", kWhere, "x") == 2.5);
    CHECK_THROWS_WITH(ParseNumber("2.5x", kWhere, "a float"),
                      Catch::Contains("test.xml:7") && Catch::Contains("a float"));
    CHECK_THROWS_AS(ParseNumber("", kWhere, "x"), SceneError);
    CHECK(ParseInteger("-12", kWhere) == -12);
    CHECK_THROWS_AS(ParseInteger("12.0", kWhere), SceneError);
    CHECK_THROWS_AS(ParseInteger("99999999999999999999", kWhere), SceneError);
    CHECK(ParseBoolean("True", kWhere));
    CHECK_FALSE(ParseBoolean("false", kWhere));
    CHECK_THROWS_AS(ParseBoolean("1", kWhere), SceneError);
}

TEST_CASE("versions are major.minor.patch", "[scene][errors]") {
    CHECK(ParseVersionMajor("0.5.0", kWhere) == 0);
    CHECK(ParseVersionMajor("3.10.2", kWhere) == 3);
    CHECK_THROWS_AS(ParseVersionMajor("3.0", kWhere), SceneError);
    CHECK_THROWS_AS(ParseVersionMajor("3..0", kWhere), SceneError);
    CHECK_THROWS_AS(ParseVersionMajor("a.b.c", kWhere), SceneError);
    CHECK_THROWS_AS(ParseVersionMajor("3.0.0.1", kWhere), SceneError);
}
