#include "scene/scene_loader.h"
#include "shapes/obj_reader.h"
#include "shapes/ply_reader.h"
#include "shapes/primitives.h"
#include "shapes/serialized_reader.h"
#include "shapes/shape_mesh.h"

#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>

using namespace aether::rt;

namespace {

const std::string kShapes = std::string(AETHER_TEST_DATA_DIR) + "/shapes/";
const std::string kMixed = std::string(AETHER_TEST_DATA_DIR) + "/mixed/";

double Area(const TriangleMesh& m) {
    double area = 0;
    for (const Triangle& t : m.triangles) {
        area += 0.5
                * Length(Cross(m.positions[t.v1] - m.positions[t.v0],
                               m.positions[t.v2] - m.positions[t.v0]));
    }
    return area;
}

// Sum of (area-weighted) geometric normals: zero for a closed, consistently oriented surface.
Vec3f NormalSum(const TriangleMesh& m) {
    Vec3f sum;
    for (const Triangle& t : m.triangles) {
        sum += Cross(m.positions[t.v1] - m.positions[t.v0], m.positions[t.v2] - m.positions[t.v0]);
    }
    return sum;
}

// A copy of `source` cut to `bytes` bytes, in the temporary directory.
std::string Truncated(const std::string& source, size_t bytes, const std::string& name) {
    std::ifstream in(source, std::ios::binary);
    std::string data((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const std::string path = (std::filesystem::temp_directory_path() / name).string();
    std::ofstream(path, std::ios::binary).write(data.data(), static_cast<std::streamsize>(bytes));
    return path;
}

void CheckMeshError(const std::string& path, int line, const std::string& fragment) {
    try {
        if (path.ends_with(".obj")) {
            ReadObj(path, true);
        } else if (path.ends_with(".ply")) {
            ReadPly(path, false);
        } else {
            ReadSerialized(path, 0);
        }
        FAIL("no error for " << path);
    } catch (const SceneError& e) {
        CHECK(e.Where().file == path);
        CHECK(e.Where().line == line);
        CHECK_THAT(e.Message(), Catch::Contains(fragment));
    }
}

} // namespace

TEST_CASE("built-in shapes have Mitsuba's extent, area and orientation", "[shapes]") {
    const TriangleMesh rectangle = MakeRectangle();
    CHECK(rectangle.triangles.size() == 2);
    CHECK(Area(rectangle) == Approx(4));
    CHECK(Normalize(NormalSum(rectangle)).z == Approx(1));
    const TriangleMesh cube = MakeCube();
    CHECK(cube.triangles.size() == 12);
    CHECK(Area(cube) == Approx(24));
    CHECK(Length(NormalSum(cube)) == Approx(0).margin(1e-5));
    // Outward: the face at +x has its normal along +x.
    for (const Triangle& t : cube.triangles) {
        const Vec3f c = (cube.positions[t.v0] + cube.positions[t.v1] + cube.positions[t.v2]) / 3;
        const Vec3f n = Cross(cube.positions[t.v1] - cube.positions[t.v0],
                              cube.positions[t.v2] - cube.positions[t.v0]);
        CHECK(Dot(n, c) > 0);
    }
    const TriangleMesh disk = MakeDisk(128);
    CHECK(disk.triangles.size() == 128);
    CHECK(Area(disk) == Approx(std::numbers::pi).epsilon(5e-4));
    CHECK(disk.Bounds().max.x == Approx(1));
    CHECK(Normalize(NormalSum(disk)).z == Approx(1));
    for (const Triangle& t : disk.triangles) {
        // No triangle spans the seam: its rim vertices' v differ by one segment.
        CHECK(disk.uvs[t.v2].y - disk.uvs[t.v1].y == Approx(1.0 / 128));
    }
}

TEST_CASE("flip_normals reverses winding and normals, to_world moves both", "[shapes]") {
    ShapeDesc shape;
    shape.type = ShapeDesc::Type::Rectangle;
    shape.toWorld = Transform::Translate({0, 0, 2}) * Transform::Scale({2, 1, 1});
    shape.flipNormals = true;
    const TriangleMesh m = BuildShapeMesh(shape);
    CHECK(Area(m) == Approx(8));
    CHECK(Normalize(NormalSum(m)).z == Approx(-1));
    CHECK(m.normals[0].z == Approx(-1));
    CHECK(m.Bounds().min.z == Approx(2));
}

TEST_CASE("OBJ polygons in every vertex form are triangulated", "[shapes]") {
    const TriangleMesh m = ReadObj(kShapes + "polygons.obj", true);
    CHECK(m.triangles.size() == 2 + 3 + 1);
    CHECK(Area(m) == Approx(1 + 1.25 + 0.5));
    // The triangle has no normals, so the mesh is shaded by its geometric normals.
    CHECK(m.normals.empty());
    // The quad's vertices lack uvs too; the distinct (v, vt, vn) combinations stay distinct.
    CHECK(m.uvs.empty());
    CHECK(m.positions.size() == 4 + 5 + 3);
}

TEST_CASE("OBJ normals and flipped uvs are kept when every vertex has them", "[shapes]") {
    const TriangleMesh m = ReadObj(std::string(AETHER_TEST_DATA_DIR) + "/scene/quad.obj", true);
    REQUIRE(m.triangles.size() == 2);
    REQUIRE(m.normals.size() == 4);
    REQUIRE(m.uvs.size() == 4);
    CHECK(m.normals[2] == Vec3f{0, 0, 1});
    CHECK(m.uvs[0].y == Approx(1)); // vt 0 0 with v flipped
    const TriangleMesh unflipped =
        ReadObj(std::string(AETHER_TEST_DATA_DIR) + "/scene/quad.obj", false);
    CHECK(unflipped.uvs[0].y == Approx(0));
}

TEST_CASE("binary and ASCII PLY meshes are read", "[shapes]") {
    const TriangleMesh binary = ReadPly(kMixed + "tetra_binary.ply", false);
    CHECK(binary.positions.size() == 4);
    CHECK(binary.triangles.size() == 4);
    CHECK(binary.normals.size() == 4);
    CHECK(binary.uvs.size() == 4);
    CHECK(Length(NormalSum(binary)) == Approx(0).margin(1e-5));
    CHECK(binary.uvs[1] == Vec2f{1, 0});
    const TriangleMesh ascii = ReadPly(kMixed + "tetra_ascii.ply", false);
    CHECK(ascii.positions.size() == 5);
    CHECK(ascii.triangles.size() == 6);
    CHECK(ascii.normals.empty());
    CHECK(Length(NormalSum(ascii)) == Approx(0).margin(1e-5));
}

TEST_CASE("serialized meshes are read by index in both format versions", "[shapes]") {
    for (const char* file : {"meshes.serialized", "meshes_v3.serialized"}) {
        const TriangleMesh triangle = ReadSerialized(kMixed + file, 0);
        CHECK(triangle.triangles.size() == 1);
        CHECK(Area(triangle) == Approx(2));
        const TriangleMesh quad = ReadSerialized(kMixed + file, 1);
        CHECK(quad.triangles.size() == 2);
        CHECK(Area(quad) == Approx(3));
        CHECK(quad.positions[1] == Vec3f{3, 0, 1});
        REQUIRE(quad.normals.size() == 4);
        CHECK(quad.normals[3] == Vec3f{0, 0, 1});
        REQUIRE(quad.uvs.size() == 4);
        CHECK(quad.uvs[2] == Vec2f{1, 1});
        CHECK(triangle.normals.empty());
    }
}

TEST_CASE("malformed OBJ files report the OBJ line", "[shapes][errors]") {
    CheckMeshError(kShapes + "bad_index.obj", 5, "refers to vertex 4 but only 3");
    CheckMeshError(kShapes + "bad_number.obj", 2, "expected a number, found \"zero\"");
    CheckMeshError(kShapes + "two_vertex_face.obj", 3, "at least 3 vertices");
    CheckMeshError(kShapes + "unknown_record.obj", 2, "unknown OBJ record \"curv\"");
}

TEST_CASE("malformed PLY files are errors", "[shapes][errors]") {
    CheckMeshError(kShapes + "bad_face.ply", 0, "refers to vertex 7 of 3");
    CheckMeshError(kShapes + "bad_header.ply", 4, "unknown PLY property type \"half\"");
    CheckMeshError(kShapes + "polygons.obj.ply", 0, "cannot open");
    const std::string cut = Truncated(kMixed + "tetra_binary.ply", 400, "aether_cut.ply");
    CheckMeshError(cut, 0, "ends early");
    CheckMeshError(kShapes + "huge_count.ply", 0, "more than the file holds");
}

TEST_CASE("corrupt serialized files are errors", "[shapes][errors]") {
    CheckMeshError(kShapes + "polygons.obj.serialized", 0, "cannot open");
    CheckMeshError(Truncated(kMixed + "meshes.serialized", 40, "aether_cut.serialized"), 0,
                   "corrupt");
    CHECK_THROWS_WITH(ReadSerialized(kMixed + "meshes.serialized", 2),
                      Catch::Contains("the file holds 2 meshes"));
    CheckMeshError(kShapes + "bad_face.ply.serialized", 0, "cannot open");
    const std::string notSerialized =
        Truncated(kMixed + "tetra_binary.ply", 100, "aether_not.serialized");
    CheckMeshError(notSerialized, 0, "bad magic number");
}

TEST_CASE("a bad mesh is reported at its <shape> with the mesh's own line", "[shapes][errors]") {
    const SceneDescription scene = LoadSceneDescription(kShapes + "mesh_errors.xml");
    try {
        BuildShapeMesh(scene.shapes.at(0));
        FAIL("no error");
    } catch (const SceneError& e) {
        CHECK(e.Where().file == kShapes + "mesh_errors.xml");
        CHECK(e.Where().line == 2);
        CHECK_THAT(e.Message(), Catch::Contains("bad_index.obj:5"));
    }
}

TEST_CASE("every truncation of a binary mesh file reads or fails with a SceneError",
          "[shapes][errors]") {
    for (const char* file : {"tetra_binary.ply", "meshes.serialized"}) {
        const std::string source = kMixed + file;
        const auto size = static_cast<size_t>(std::filesystem::file_size(source));
        int errors = 0;
        for (size_t length = 0; length < size; ++length) {
            const std::string cut = Truncated(source, length, std::string("aether_prefix_") + file);
            try {
                if (std::string(file).ends_with(".ply")) {
                    ReadPly(cut, false);
                } else {
                    ReadSerialized(cut, 0);
                }
            } catch (const SceneError&) {
                ++errors;
            }
        }
        CHECK(errors == static_cast<int>(size));
    }
}
