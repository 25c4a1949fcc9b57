// The value syntax of Mitsuba XML attributes: numbers, lists of numbers ("1, 2, 3" or
// "1 2 3"), integers, booleans, versions, and the 0.x to 3.x renaming of parameter names.
// Malformed text is a SceneError at the given location.
#pragma once

#include "scene/scene_error.h"

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace aether::rt {

std::string Trim(std::string_view s);
// Splits on commas and whitespace, as Mitsuba does for vectors, colours and matrices.
std::vector<std::string> SplitList(std::string_view s);
// "maxDepth" -> "max_depth", "intIOR" -> "int_ior": Mitsuba 3's upgrade of 0.x names.
std::string CamelToSnake(std::string_view name);

// `what` names the expected value in the message ("a float", "angle", ...).
double ParseNumber(std::string_view text, const SourceLocation& where, const char* what);
std::vector<double> ParseNumbers(std::string_view text, const SourceLocation& where,
                                 const char* what);
int64_t ParseInteger(std::string_view text, const SourceLocation& where);
bool ParseBoolean(std::string_view text, const SourceLocation& where); // true/false, any case
// The major version of "major.minor.patch".
int ParseVersionMajor(std::string_view text, const SourceLocation& where);

} // namespace aether::rt
