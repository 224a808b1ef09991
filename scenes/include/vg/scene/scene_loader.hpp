#pragma once
// Loading the JSON scene format (docs/vtk.md describes it). Errors are JsonFileError
// ("file:line:column: what is wrong"): malformed JSON, wrong types, unknown keys, duplicate
// names, mesh files that do not exist, and values beyond the limits of vg/scene/limits.hpp.
#include <filesystem>

#include "vg/scene/json_file.hpp"
#include "vg/scene/scene.hpp"

namespace vg::scene {

Scene load_scene(const std::filesystem::path& path);
Scene parse_scene(const JsonFile& file);

// The "interaction" block alone (also usable as a standalone config file for applications
// that attach the style to their own scene).
Interaction parse_interaction(const JsonValue& value);
Interaction load_interaction(const std::filesystem::path& path);

}  // namespace vg::scene
