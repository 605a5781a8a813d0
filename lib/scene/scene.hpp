// The task description: a 2D world seen from above (docs/design.md, "The problem").
//
// Everything is in metres, world frame, axis-aligned (none of the 15 tasks rotates a body).
// This is plain data; loading/saving lives in scene_json.hpp, the rai importer in rai_import.hpp.
#pragma once

#include <Eigen/Core>

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace segman {

using Vec2 = Eigen::Vector2d;

/// An axis-aligned rectangle with rounded corners (rai `ssBox` seen from above): the Minkowski
/// sum of a rectangle of extents `size - 2r` with a disc of radius r = `corner_radius`.
struct RoundedBox {
  Vec2 center = Vec2::Zero();  ///< world position (walls) or offset from the body origin (parts)
  Vec2 size = Vec2::Zero();    ///< full extents along x and y, corners included
  double corner_radius = 0.0;  ///< 0 <= r <= min(size)/2
};

/// A named box: a static wall/block, or one part of a movable body.
struct NamedBox {
  std::string name;
  RoundedBox box;
};

/// A movable rigid body: the goal object or an obstacle. Compound bodies (Lock's `obj1` with its
/// children `obj1_s1`, `obj1_s2`) have several parts that move together.
struct Body {
  std::string name;
  Vec2 position = Vec2::Zero();  ///< world position of the body origin (its root frame)
  std::vector<NamedBox> parts;   ///< part centres are relative to `position`
};

/// The disc agent (rai `ssCylinder` with joint `transXY`). It has no orientation.
struct Agent {
  std::string name = "ego";
  Vec2 position = Vec2::Zero();
  double radius = 0.2;
};

/// The goal region: solved when the goal object's centre is at `center` (within the validator's
/// tolerance, see plan/validator.hpp).
struct Goal {
  std::string name = "goal";
  Vec2 center = Vec2::Zero();
  Vec2 size = Vec2(0.2, 0.2);
};

/// A goal object and the goal region it must end in. A multi-object scene has several, each
/// object with its own goal.
struct ObjectGoal {
  std::string object;
  Goal goal;
};

/// Where every movable body is; the agent position is part of it. Indexed like Scene::bodies.
struct Configuration {
  Vec2 agent = Vec2::Zero();
  std::vector<Vec2> bodies;
};

/// Where a procedurally generated scene came from (`segman_bench generate`, lib/generator/):
/// enough to make it again and to group results by family and knob.
struct GeneratorRecord {
  std::string program;      ///< the generator, e.g. "segman_bench generate"
  int version = 0;          ///< of its algorithm: a change in the scenes it makes bumps it
  std::string family;       ///< e.g. "grid", "rooms", "large"
  std::uint64_t seed = 0;   ///< the suite's seed (--seed)
  int index = 0;            ///< the scene's index in its suite
  std::map<std::string, double> parameters;   ///< the family's knobs as drawn for this scene
  std::map<std::string, double> certificate;  ///< figures of the discrete checks it passed
  bool operator==(const GeneratorRecord&) const = default;
};

/// A whole task. `bodies` holds every movable body (goal object included); only those named in
/// `movable_obstacles` (and the goal object) may be moved by a planner, the others are obstacles
/// that happen to be movable in the reference scene.
struct Scene {
  /// Newest version of the JSON scene format (scene_json.hpp). Version 2 adds the optional
  /// `generator` record, version 3 the list `goal_objects` in place of `goal_object` and `goal`;
  /// a scene is written in the lowest version that holds it.
  static constexpr int kFormatVersion = 3;

  // Task metadata.
  std::string task;        ///< file name, e.g. "maze-easy"
  std::string paper_name;  ///< e.g. "Maze Easy"
  std::string category;    ///< "no-obstacle" or "with-obstacle"
  std::string source;      ///< provenance note (e.g. the .g file it was imported from)

  // Geometry.
  Vec2 arena_min = Vec2(-2.05, -2.05);  ///< floor extents
  Vec2 arena_max = Vec2(2.05, 2.05);
  std::vector<NamedBox> walls;  ///< static boxes, outer walls included
  Agent agent;
  std::vector<Body> bodies;
  std::string goal_object = "obj";
  Goal goal;
  std::vector<std::string> movable_obstacles;
  /// Further goal objects, each with its own goal (empty in a single-object scene). The task is
  /// done when every goal object, `goal_object` and these, lies at its own goal. Single-object
  /// planners place `goal_object` only.
  std::vector<ObjectGoal> more_goals;

  /// Set for generated scenes only.
  std::optional<GeneratorRecord> generator;

  /// Index of the body called `name` in `bodies`, or -1.
  int body_index(std::string_view name) const;
  /// Index of the goal object in `bodies` (the loader guarantees it exists).
  int goal_object_index() const;
  /// Every goal object with its goal, `goal_object` first.
  std::vector<ObjectGoal> object_goals() const;
  /// Indices of `movable_obstacles` in `bodies`, in the order listed.
  std::vector<int> movable_obstacle_indices() const;
  /// The initial configuration: agent and body positions as given.
  Configuration initial_configuration() const;
};

/// The world-frame footprint of a body part when the body origin is at `body_position`.
inline RoundedBox part_at(const NamedBox& part, const Vec2& body_position) {
  return RoundedBox{body_position + part.box.center, part.box.size, part.box.corner_radius};
}

}  // namespace segman
