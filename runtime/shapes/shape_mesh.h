// A scene's shape as a world-space triangle mesh: files read, built-in shapes generated,
// to_world, face_normals and flip_normals applied.
#pragma once

#include "scene/scene_description.h"
#include "shapes/triangle_mesh.h"

namespace aether::rt {

// For every shape type but Sphere (which stays analytic). Errors in a mesh file are reported
// at the <shape> that names it, with the mesh file's own location in the message.
TriangleMesh BuildShapeMesh(const ShapeDesc& shape);

} // namespace aether::rt
