// The collision world: a Box2D world built from a Scene, and the geometric queries that the
// planners and the validator call in tight loops.
//
// Shapes:  every wall and every part of a movable body is one Box2D polygon. The walls sit in one
//          Box2D dynamic tree (b2DynamicTree, the broad phase of a b2World) in world coordinates;
//          each movable body has a tree of its own parts in the body's frame, so moving a body
//          moves no proxy, and a query skips a whole body (its bounds, or the `ignore` mask)
//          without visiting its parts. Building is O(n log n) in the shapes: no b2World, whose
//          first step would pair every two overlapping walls. The agent is not a shape: it is a
//          disc passed to each query, because every query asks "what if it were here".
// Corners: a rounded box is represented exactly: a b2PolygonShape of the core rectangle
//          (size - 2r) whose skin radius m_radius is the corner radius r (never Box2D's default
//          1 cm skin; r = 0 gives a sharp box). Box2D's distance and manifold routines include that
//          radius, so distances are to the true rounded shape: near a corner, the distance from a
//          disc of radius R at p is |p - core corner| - r - R. (A core thinner than
//          WorldParameters::min_core_half_extent is widened to it, the radius shrinking as much.)
// Queries: the broad phase is Box2D's dynamic trees, the narrow phase Box2D's GJK and contact
//          manifolds (narrow_phase.hpp), evaluated in a frame centred on the query shape so that
//          float arithmetic stays accurate.
// Signs:   a signed distance is positive for a gap and negative for a penetration (its depth);
//          it is continuous across 0 and its gradient with respect to the query's position is
//          Proximity::normal, so the optimizer can use it as a constraint with its derivative.
// Units:   metres. Box2D stores float; in the query's local frame, distances are accurate to
//          ~1e-7 m (tests/world check 1e-6).
// Threads: the const queries do not modify anything and may run concurrently with each other, but
//          not with set_body_position / set_configuration.
#pragma once

#include "scene/scene.hpp"
#include "scene/scene_limits.hpp"
#include "world/world_parameters.hpp"

#include <cstdint>
#include <memory>
#include <vector>

class b2DynamicTree;
class b2PolygonShape;
class b2Shape;

namespace segman {

/// A set of body indices (bit i = Scene::bodies[i]); scenes have far fewer than 64 bodies.
using BodyMask = std::uint64_t;
/// The most bodies a World (and so a scene) can hold: one bit each in a BodyMask.
inline constexpr int kMaxBodies = 64;
static_assert(SceneLimits{}.max_bodies <= static_cast<std::size_t>(kMaxBodies),
              "a scene the loader accepts must fit a World");
inline constexpr BodyMask body_bit(int body) { return BodyMask{1} << body; }

/// What a shape in the world is: a wall (index into Scene::walls) or a part of a movable body.
struct ShapeRef {
  enum class Kind { Wall, Body } kind = Kind::Wall;
  int index = -1;  ///< wall index or body index
  int part = 0;    ///< part index within the body (0 for walls)
};

/// The signed distance between a query shape A and a world shape B: positive = gap,
/// negative = penetration depth. `normal` is the unit vector from B towards A, so moving A
/// along `normal` increases the distance (d distance / d position_A = normal).
struct Proximity {
  ShapeRef other;
  double distance = 0.0;
  Vec2 point_on_query = Vec2::Zero();  ///< witness point on A
  Vec2 point_on_other = Vec2::Zero();  ///< witness point on B
  Vec2 normal = Vec2::UnitX();
  int query_part = 0;  ///< which part of a queried body is A (0 for a disc or a box)
};

class World {
 public:
  /// Throws std::invalid_argument when the scene has more than kMaxBodies bodies
  /// (world/scene_check.hpp reports that as an InputError first).
  explicit World(const Scene& scene);
  /// With non-default numerical settings (world_parameters.hpp).
  World(const Scene& scene, const WorldParameters& parameters);
  ~World();
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  const Scene& scene() const { return scene_; }
  const WorldParameters& parameters() const { return parameters_; }
  int body_count() const { return static_cast<int>(scene_.bodies.size()); }

  // ---- The current configuration of the movable bodies (the agent is passed to queries). ----
  void set_body_position(int body, const Vec2& position);
  Vec2 body_position(int body) const;
  /// Sets every body position from `config` (config.agent is ignored here).
  void set_configuration(const Configuration& config);
  /// The current body positions, with `agent` as the agent position.
  Configuration configuration(const Vec2& agent) const;

  // ---- Boolean checks: the hot path of sampling-based planning. ----
  // A shape "collides" when it penetrates a wall or a body not in `ignore` by more than
  // `tolerance` (metres; 0 = any overlap): signed distance < -tolerance. Touching is no collision.

  /// A disc of `radius` at `center` (the agent, or the agent with a different radius).
  bool disc_collides(const Vec2& center, double radius, BodyMask ignore = 0,
                     double tolerance = 0.0) const;
  /// Body `body` with its origin at `position` (the body itself is always ignored).
  bool body_collides(int body, const Vec2& position, BodyMask ignore = 0,
                     double tolerance = 0.0) const;
  /// An arbitrary rounded box in world coordinates (e.g. an inflated object-as-agent footprint).
  bool box_collides(const RoundedBox& box, BodyMask ignore = 0, double tolerance = 0.0) const;

  // ---- Signed distances: constraints of the trajectory optimization. ----
  // Each Proximity found is appended (out is not cleared); "within margin" = distance <= margin,
  // so margin 0 lists exactly the shapes touched or penetrated.

  /// Every wall/body shape (not in `ignore`) within `margin` of the disc, appended to `out`.
  void disc_proximities(const Vec2& center, double radius, BodyMask ignore, double margin,
                        std::vector<Proximity>& out) const;
  /// Every shape within `margin` of any part of `body` placed at `position`, appended to `out`
  /// (the body itself and bodies in `ignore` excluded). point_on_query lies on that body. One entry
  /// per (part, shape) pair, so a compound body may report the same wall once per part
  /// (Proximity::query_part says which).
  void body_proximities(int body, const Vec2& position, BodyMask ignore, double margin,
                        std::vector<Proximity>& out) const;
  /// Signed distance from the disc to body `body` at its current position (closest part):
  /// the touch constraint of a grasp is disc_body_distance(...).distance == 0. No margin: exact at
  /// any distance. `other.part` names the closest part (+infinity for a body without parts).
  Proximity disc_body_distance(const Vec2& center, double radius, int body) const;

  // ---- Stability (the paper's stableOn after a release). ----
  /// True when, with the bodies at `config` made dynamic and the agent as a static disc at
  /// config.agent, one Box2D step moves no body by more than `max_motion` metres (i.e. nothing
  /// overlaps enough for the solver to push it out). Does not change this world.
  /// The test uses a dynamic copy built WorldParameters::stability_length_scale times larger
  /// (see there why); with the default parameters, overlaps under ~2 mm pass (~3 mm between two
  /// bodies): the validator's penetration check at 1 mm is the finer test, this one asks whether
  /// the physics would push anything.
  bool is_stable(const Configuration& config, double max_motion = 1e-3) const;
  /// The largest displacement (metres) of any body in that step: what is_stable compares.
  double release_motion(const Configuration& config) const;

 private:
  struct ShapeEntry;  // one shape: its ShapeRef, Box2D polygon and bounds in its owner's frame
  struct BodyShapes;  // a body's parts: where they are in shapes_, their bounds and tree
  template <class Visit>
  void for_each_shape_near(const Vec2& lower, const Vec2& upper, BodyMask ignore, Visit&& visit) const;
  template <class OnProximity>
  void for_each_polygon_proximity(const b2Shape& query, const Vec2& lower, const Vec2& upper,
                                  const Vec2& origin, BodyMask ignore, double margin, OnProximity&& on) const;
  template <class OnProximity>
  void for_each_part_proximity(int body, const Vec2& position, BodyMask ignore, double margin,
                               OnProximity&& on) const;
  /// A narrow-phase result (in the frame centred at `origin`) as a world-frame Proximity.
  static Proximity in_world_frame(Proximity proximity, const ShapeRef& other, const Vec2& origin);
  /// Where the owner (wall or body) of a shape is: the origin of the shape's polygon.
  Vec2 owner_position(const ShapeRef& ref) const;

  Scene scene_;
  WorldParameters parameters_;
  std::vector<ShapeEntry> shapes_;  ///< walls, then the parts of body 0, body 1, ...
  std::unique_ptr<b2DynamicTree> wall_tree_;  ///< proxies of the walls, world coordinates
  std::vector<BodyShapes> bodies_;            ///< one per Scene body
  std::vector<Vec2> body_positions_;
};

}  // namespace segman
