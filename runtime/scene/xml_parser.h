// Mitsuba XML (the 0.5/0.6 camelCase dialect and 3.x) to a generic SceneNode tree: resolves
// <default> and $name substitution, <include>, <ref>/id and <alias>, builds <transform>s,
// converts spectra to RGB and upgrades old-dialect parameter names. It interprets no plugin;
// the scene loader does that and reports whatever the tree holds that no plugin consumed.
#pragma once

#include "scene/scene_node.h"

#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace aether::rt {

// Values for $name in attributes; they take precedence over a scene's <default>s.
using SceneParameters = std::map<std::string, std::string, std::less<>>;

struct ParsedScene {
    std::shared_ptr<const SceneNode> root; // kind Scene; top-level objects are its children
    std::vector<std::string> warnings;     // "file:line: warning: ..."
};

// Throws SceneError on malformed XML, unknown elements or attributes, bad values, undefined
// ids or parameters, missing or recursive includes.
ParsedScene ParseSceneFile(const std::filesystem::path& path, const SceneParameters& params = {});

// As ParseSceneFile, for XML held in memory: `fileName` names it in messages, and relative
// paths in it (includes, spectra, meshes) resolve against fileName's directory.
ParsedScene ParseSceneString(std::string_view xml, const std::string& fileName,
                             const SceneParameters& params = {});

} // namespace aether::rt
