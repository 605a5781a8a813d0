// The JSON scene format (format_version 1, units metres), documented in docs/formats.md.
//
// Reading is strict: a missing, mistyped or unknown field, a wrong format_version or any rule of
// scene_validation.hpp broken is an InputError "FILE: FIELD: problem" with FIELD the JSON path
// (e.g. `bodies[2].parts[0].size`). Geometric overlap in the initial state is NOT checked here
// (that needs the collision world: see world/scene_check.hpp).
//
// Writing is deterministic: fixed key order (the order of docs/formats.md), two-space indentation,
// numeric arrays on one line, numbers printed so that they parse back to the same double, so
// parse_scene(scene_to_json(s)) == s exactly and save/load/save is byte-identical.
#pragma once

#include "scene/scene.hpp"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <string>

namespace segman {

/// The JSON path of goal object k (index into Scene::object_goals()) and of its goal, as errors
/// name them: `goal_object` and `goal` in a single-object scene, `goal_objects[k].object` and
/// `goal_objects[k].goal` in a multi-object one.
std::string goal_object_path(const Scene& scene, std::size_t k);
std::string goal_path(const Scene& scene, std::size_t k);

/// Builds a Scene from an already parsed JSON document; `file` is only used in error messages.
Scene parse_scene(const nlohmann::json& j, const std::string& file);

/// Reads and parses a scene file. Not JSON, truncated, unreadable: InputError naming the file.
Scene load_scene(const std::filesystem::path& path);

/// The JSON document of `scene` (keys in the documented order when dumped by save_scene).
nlohmann::json scene_to_json(const Scene& scene);

/// The text save_scene writes: pretty, stable, ending with a newline.
std::string scene_to_text(const Scene& scene);

/// Writes scene_to_text(scene) to `path`; a failure to write is an InputError naming the path.
void save_scene(const Scene& scene, const std::filesystem::path& path);

}  // namespace segman
