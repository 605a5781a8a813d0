// The task description: a 2D world seen from above (docs/design.md, "The problem").
//
// Everything is in metres, world frame. A shape may be turned about z by its `angle` (scene format
// 4, docs/planar-geometry.md); nothing rotates while a plan runs: a carried body keeps the angle
// it starts with. This is plain data; loading/saving lives in scene_json.hpp, the rai importer in rai_import.hpp.
#pragma once

#include <Eigen/Core>

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace segman {

using Vec2 = Eigen::Vector2d;

/// The three forms a wall or a body part can take.
enum class ShapeKind {
  Box,      ///< a rectangle with rounded corners (rai `ssBox` seen from above)
  Disc,     ///< a disc (rai `cylinder`/`ssCylinder` standing upright)
  Polygon,  ///< a convex polygon with an optional skin (rai `ssCvx` seen from above)
};

/// The footprint of a wall or a body part; named for its commonest form, the rounded box (every
/// scene of format 1 to 3 has only those). In every form the shape is a convex core grown by a
/// disc of radius `corner_radius` (Minkowski sum), then turned by `angle` about `center`:
///   - Box: the core is a rectangle of extents `size - 2r` centred at `center`;
///   - Disc: size = (2r, 2r) and corner_radius = r, i.e. exactly a box whose core is a point, so
///     code that handles rounded boxes handles discs exactly (the angle of a disc is kept for
///     export but changes nothing);
///   - Polygon: the core is `vertices` (counter-clockwise, in the part's frame: relative to
///     `center`, before the turn), `corner_radius` the skin radius; `size` is unused (zero).
struct RoundedBox {
  RoundedBox() = default;
  RoundedBox(const Vec2& center_, const Vec2& size_, double corner_radius_, double angle_ = 0.0,
             ShapeKind kind_ = ShapeKind::Box, std::vector<Vec2> vertices_ = {})
      : center(center_), size(size_), corner_radius(corner_radius_), angle(angle_), kind(kind_),
        vertices(std::move(vertices_)) {}

  Vec2 center = Vec2::Zero();  ///< world position (walls) or offset from the body origin (parts)
  Vec2 size = Vec2::Zero();    ///< Box/Disc: full extents in the shape's own frame, corners included
  double corner_radius = 0.0;  ///< Box: 0 <= r <= min(size)/2; Disc: its radius; Polygon: skin radius
  double angle = 0.0;          ///< radians about z, counter-clockwise
  ShapeKind kind = ShapeKind::Box;
  std::vector<Vec2> vertices;  ///< Polygon only: the core's vertices, counter-clockwise

  bool operator==(const RoundedBox&) const = default;
};

/// A disc of `radius` at `center`, in the RoundedBox form described there.
inline RoundedBox make_disc(const Vec2& center, double radius) {
  return RoundedBox{center, Vec2::Constant(2 * radius), radius, 0.0, ShapeKind::Disc, {}};
}

/// Whether `shape` is a rounded box whose sides are parallel to the axes (a disc counts, at any
/// angle): the only form scene formats 1 to 3 have, and the one every axis-aligned code path
/// handles as it always did.
bool is_axis_aligned(const RoundedBox& shape);

/// The core polygon of `shape` in the world (or body) frame: its vertices turned by `angle` and
/// placed at `center`, counter-clockwise; a box gives its 4 core corners, a disc its centre. The
/// shape is this polygon grown by corner_radius.
std::vector<Vec2> core_vertices(const RoundedBox& shape);

/// The Minkowski sum of `box` with a disc of radius `margin` (sides + 2 margin, radius + margin;
/// a turned box or a polygon keeps its form, its skin grown by margin): exact for every form.
RoundedBox grown(const RoundedBox& box, double margin);

/// The smallest axis-aligned rectangle holding `shape` (skin included): exact extents, e.g. for
/// the arena containment test.
struct Bounds {
  Vec2 lower = Vec2::Zero();
  Vec2 upper = Vec2::Zero();
};
Bounds shape_bounds(const RoundedBox& shape);

/// A named box: a static wall/block, or one part of a movable body.
struct NamedBox {
  std::string name;
  RoundedBox box;
  bool operator==(const NamedBox&) const = default;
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
  Goal() = default;
  Goal(std::string name_, const Vec2& center_, const Vec2& size_, double angle_ = 0.0)
      : name(std::move(name_)), center(center_), size(size_), angle(angle_) {}

  std::string name = "goal";
  Vec2 center = Vec2::Zero();
  Vec2 size = Vec2(0.2, 0.2);
  double angle = 0.0;  ///< radians about z: the region may be a turned box (format 4)
};

/// The goal region as a (sharp, possibly turned) box.
inline RoundedBox goal_region(const Goal& goal) {
  return RoundedBox{goal.center, goal.size, 0.0, goal.angle, ShapeKind::Box, {}};
}

/// Whether the interiors of two sharp boxes (corner radius ignored) overlap: touching is no
/// overlap. Exactly the old axis-aligned test when both are at angle 0, else the separating axis
/// test on their corners.
bool regions_overlap(const RoundedBox& a, const RoundedBox& b);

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
  /// `generator` record, version 3 the list `goal_objects` in place of `goal_object` and `goal`,
  /// version 4 shape angles, discs and convex polygons; a scene is written in the lowest version
  /// that holds it.
  static constexpr int kFormatVersion = 4;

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
  RoundedBox box = part.box;
  box.center += body_position;
  return box;
}

}  // namespace segman
