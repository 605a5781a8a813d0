// Writes a Scene as a rai `.g` file that import_rai (rai_import.hpp) reads back to the same scene
// (`segman_bench export-rai`), so that rai-based tools can run the project's scenes.
//
// The file: a `world` root; `floor` (an ssBox whose extents are the arena); every wall as a
// contact shape under `world`; the agent as an ssCylinder with joint transXY marked `gripper`, its
// limits the arena and sampled uniformly within them (rai's path finder needs limits); each
// body as a frame with `joint: rigid` carrying its first part (when that part bears the body's
// name) and the other parts as child frames; the agent and each body under a fixed frame
// `<name>Joint` that holds its height (rai keeps only x, y of a transXY joint's own pose; the rai
// scenes of the published SeGMan, which its code reads, are laid out so); the goal as a non-contact box marked `goal`. The goal
// object is marked `movable_go`, the movable obstacles `movable_o`. Shapes: a box is an ssBox
// [sx sy h r], a disc a cylinder [h r], a polygon an ssCvx whose `core` lists its vertices (z = 0)
// and `size` [r] its skin; a turn is the quaternion of the pose [x y z qw 0 0 qz]. Numbers are
// written as the shortest text that reads back as the same double: positions come back exactly,
// angles within ~1e-15 rad.
//
// What the importer cannot read back is refused (InputError naming the field): a name that rai
// cannot hold (blank, brackets, quotes, comma, braces), a `<name>Joint` that another frame bears, and a scene of several goal objects whose
// names do not pair (objK with goalK, as import_rai pairs them).
#pragma once

#include "scene/scene.hpp"

#include <filesystem>
#include <string>

namespace segman {

/// The .g text of `scene`; `file` names the output in errors.
std::string scene_to_rai(const Scene& scene, const std::string& file);

/// Writes scene_to_rai(scene, scene_file) to `path`: errors in the scene name `scene_file`.
void export_rai(const Scene& scene, const std::filesystem::path& path, const std::string& scene_file);

}  // namespace segman
