#include "shapes/shape_mesh.h"

#include "shapes/obj_reader.h"
#include "shapes/ply_reader.h"
#include "shapes/primitives.h"
#include "shapes/serialized_reader.h"

namespace aether::rt {

namespace {

TriangleMesh ReadMeshFile(const ShapeDesc& shape) {
    try {
        switch (shape.type) {
        case ShapeDesc::Type::Obj:
            return ReadObj(shape.filename, shape.flipTexCoords);
        case ShapeDesc::Type::Ply:
            return ReadPly(shape.filename, shape.flipTexCoords);
        default:
            return ReadSerialized(shape.filename, shape.shapeIndex);
        }
    } catch (const SceneError& e) {
        throw SceneError(shape.where, "cannot load mesh: " + std::string(e.what()));
    }
}

} // namespace

TriangleMesh BuildShapeMesh(const ShapeDesc& shape) {
    TriangleMesh mesh;
    switch (shape.type) {
    case ShapeDesc::Type::Obj:
    case ShapeDesc::Type::Ply:
    case ShapeDesc::Type::Serialized:
        mesh = ReadMeshFile(shape);
        break;
    case ShapeDesc::Type::Rectangle:
        mesh = MakeRectangle();
        break;
    case ShapeDesc::Type::Cube:
        mesh = MakeCube();
        break;
    case ShapeDesc::Type::Disk:
        mesh = MakeDisk();
        break;
    case ShapeDesc::Type::Sphere:
        throw SceneError(shape.where, "a sphere is analytic and has no triangle mesh");
    }
    if (shape.faceNormals) {
        mesh.normals.clear();
    }
    mesh.ApplyTransform(shape.toWorld);
    if (shape.flipNormals) {
        mesh.FlipNormals();
    }
    return mesh;
}

} // namespace aether::rt
