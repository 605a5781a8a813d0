// The checks of a scene that need the collision world: nothing overlaps in the initial state.
// (Everything else about a scene file is checked by scene/scene_validation.hpp when it is loaded.)
#pragma once

#include "scene/scene.hpp"
#include "world/world_parameters.hpp"

#include <filesystem>
#include <string>

namespace segman {

/// Throws InputError(file, field, problem) when, in the initial configuration, the agent overlaps a
/// wall or a body (field "agent"), or a body overlaps a wall or another body (field "bodies[i]",
/// the problem naming both and the depth), deeper than parameters.initial_overlap_tolerance;
/// touching is allowed. Also when the scene has more bodies than a World holds (field "bodies").
void check_initial_state(const Scene& scene, const std::string& file, const WorldParameters& parameters = {});

/// A task scene ready for planning: segman::load_scene(file) (scene/scene_json.hpp), then
/// check_initial_state. Every failure is an InputError naming the file.
Scene load_task_scene(const std::filesystem::path& file);

}  // namespace segman
