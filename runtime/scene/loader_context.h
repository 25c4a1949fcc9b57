// Shared state of the scene loader's parts (scene_loader.cpp, bsdf_loader.cpp): the
// description being filled and the objects already converted, so that an object referenced
// several times (<ref id="white"/>) becomes one entry.
#pragma once

#include "scene/node_reader.h"
#include "scene/scene_description.h"

#include <filesystem>
#include <map>

namespace aether::rt {

struct LoaderContext {
    SceneDescription& scene;
    std::map<const SceneNode*, int> bsdfIndex;
    std::map<const SceneNode*, int> textureIndex;
    int defaultBsdf = -1;
};

// A file parameter (filename="...") resolved against the directory of the XML file that wrote
// it; fails at that line when the file does not exist.
std::string ResolveFile(const NodeReader& reader, const Property& p, const char* what);

// A required string parameter holding a file name, resolved and checked.
std::string ReadFileParameter(NodeReader& reader, std::string_view name, const char* what);

// A float parameter that must be > 0 (or >= 0 with allowZero).
float ReadPositive(NodeReader& reader, std::string_view name, float fallback,
                   bool allowZero = false);

int ReadBsdf(LoaderContext& ctx, const SceneNode& node);
int ReadTexture(LoaderContext& ctx, const SceneNode& node);

} // namespace aether::rt
