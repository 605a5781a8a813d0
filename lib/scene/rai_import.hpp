// Imports a rai `.g` scene (the reference implementation's format) into a Scene, so the 15
// reference tasks and other rai scenes (e.g. procedurally generated ones) need no hand work.
// Syntax: rai_graph.hpp; frames and poses: rai_frames.hpp. The mapping to the 2D task:
//
//   arena       the box of the frame `floor` (centre +- size/2)
//   agent       the frame named `agent`: an ssCylinder (size [height radius corner]) or cylinder
//               (size [height radius]); its world x, y and radius
//   bodies      every frame with `joint: rigid` (other than the agent), in file order, with its
//               contact shapes and those of its descendants that have no joint of their own as
//               parts (Lock's obj1 with obj1_s1, obj1_s2); part centres relative to the body frame
//   walls       every other contact shape (contact != 0) with no joint on its path to the root,
//               except the floor and the goal
//   goal        the frame named `goal`: its world x, y and x, y extents
//   obstacles   `obstacles`, which must all be bodies; the goal object is `object`
// Roles left empty in the options are read from the markers rai scene files carry: the agent is
// the frame marked `agent` (an attribute, or a key of its `logical: { ... }`; `gripper` in the
// reference files), the goal object the frame marked `movable_go`, the movable obstacles every frame marked `movable_o`, the goal the frame
// marked `goal`. Without a marker the names ego, obj and goal are used, and no obstacles. Two
// frames with the marker of a single role are an InputError naming both and the option to use,
// except for the goal object: several frames marked `movable_go`, each paired one to one with a
// `goal` frame of the same trailing number (obj1 with goal1, ...), make a multi-object scene whose
// first goal object is the first such frame in the file.
// Shapes: ssBox size [sx sy sz r] -> extents sx, sy and corner radius r; box [sx sy sz] -> r = 0;
// a cylinder used as a wall or body part becomes a disc (shape "disc", scene format 4). Heights (z) are ignored. Frames without a shape, camera and
// marker frames, and non-contact shapes (goal_visible, goalLarge, ...) are not geometry.
//
// Rotations: a shape may have any rotation about z however the file writes it (Q or X, a
// quaternion, d(...) or t(...), through any chain of parents, a turned `world` included). A shape
// whose world rotation tilts its z axis is rejected. A box turned by a multiple of 90 degrees
// (within SceneLimits::rotation_tolerance) gets its x and y extents swapped and stays
// axis-aligned; any other turn becomes its `angle` (scene format 4). A disc may have any rotation
// about z. A turned floor gives the arena its bounding box. Anything else the importer cannot
// represent (unsupported shape, a joint other
// than rigid on a contact shape, unknown agent/object/goal/obstacle frame) is an InputError naming
// the file and the frame. The result then passes validate_scene() (scene_validation.hpp); initial
// overlaps are left to world/scene_check.hpp. Size caps (SceneLimits): at most max_rai_frames
// frames after Include, max_includes Include lines expanded, then the scene caps of
// validate_scene; every step is linear (or n log n) in the frames, however long the parent chains.
#pragma once

#include "scene/scene.hpp"
#include "scene/scene_limits.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace segman {

struct RaiImportOptions {
  /// Frames of the agent, the goal object and the goal; empty: from the markers, else ego, obj,
  /// goal.
  std::string agent, object, goal;
  /// The movable obstacles the planner may move; empty: the frames marked movable_o.
  std::vector<std::string> obstacles;
  std::string task;        ///< default: the file's stem
  std::string paper_name;  ///< default: the task name
  std::string category;    ///< default: "with-obstacle" if obstacles are given, else "no-obstacle"
  std::string floor = "floor";  ///< the frame whose box gives the arena bounds
};

Scene import_rai(const std::filesystem::path& g_file, const RaiImportOptions& options,
                 const SceneLimits& limits = {});

}  // namespace segman
