// Loads a Mitsuba XML scene into a SceneDescription: every plugin's parameters read and
// checked, unknown plugins, unknown or unused parameters and missing files reported as a
// SceneError with the file and line that caused it.
#pragma once

#include "scene/node_reader.h"
#include "scene/scene_description.h"
#include "scene/xml_parser.h"

#include <filesystem>
#include <string>
#include <string_view>

namespace aether::rt {

SceneDescription LoadSceneDescription(const std::filesystem::path& path,
                                      const SceneParameters& params = {});

// For XML held in memory; relative paths resolve against fileName's directory.
SceneDescription LoadSceneDescriptionFromString(std::string_view xml, const std::string& fileName,
                                                const SceneParameters& params = {});

// Interprets an already parsed tree (used by both of the above).
SceneDescription DescribeScene(const ParsedScene& parsed);

// Reads the integrator's `max_depth` in Mitsuba's convention (-1: unbounded, 1: only emitters
// seen directly, 2: direct lighting) and checks it; consumes the parameter.
int ReadMaxDepth(NodeReader& integrator, int fallback = -1);

} // namespace aether::rt
