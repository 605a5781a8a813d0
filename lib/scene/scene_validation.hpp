// The semantic rules every Scene must satisfy, whichever way it was made (JSON loader, rai
// importer, a test). Both loaders call validate_scene() last, so a Scene that reaches a planner
// is well formed.
//
// Checked here (each failure is an InputError "FILE: FIELD: problem", FIELD being the JSON path of
// the offending value, e.g. `bodies[2].parts[0].size`, and the problem naming the body):
//   - at most SceneLimits::max_walls walls, max_bodies bodies and max_parts parts in all;
//   - metadata: non-empty task, category "no-obstacle" or "with-obstacle";
//   - every number finite and of magnitude <= SceneLimits::max_magnitude;
//   - arena_min < arena_max on both axes;
//   - every extent and the agent radius > 0; 0 <= corner_radius <= min(size)/2;
//   - non-empty names, unique across walls, bodies, parts, agent and goal (a body's part may carry
//     its own body's name: rai's compound bodies name the root shape after the body);
//   - every body has at least one part;
//   - every goal object and every movable obstacle name an existing body; goal objects and
//     obstacles are listed once and no obstacle is a goal object; the goal regions of a
//     multi-object scene do not overlap (two objects cannot end on one goal);
//   - the agent disc, every wall, every body part (at its initial position) and every goal region
//     lie inside the arena bounds (up to SceneLimits::containment_slack).
//
// NOT checked here: geometric overlap of bodies, walls and agent in the initial state, and whether
// the goal can be reached. Those need the collision world and live in world/scene_check.hpp.
#pragma once

#include "scene/scene.hpp"
#include "scene/scene_limits.hpp"

#include <string>

namespace segman {

/// Throws InputError(file, field, problem) on the first rule `scene` breaks (see above).
void validate_scene(const Scene& scene, const std::string& file, const SceneLimits& limits = {});

}  // namespace segman
