// The collision world: a Box2D world built from a Scene, and the geometric queries that the
// planners and the validator call in tight loops.
//
// Bodies:  walls -> one static b2Body each; every movable Scene body -> one b2Body with one
//          polygon fixture per part (compound bodies are one body). The agent is not a b2Body:
//          it is a disc passed to each query, because every query asks "what if it were here".
// Corners: a rounded box is represented exactly: a b2PolygonShape of the core rectangle
//          (size - 2r) whose skin radius m_radius is the corner radius r. Box2D's distance and
//          manifold routines include that radius, so distances are to the true rounded shape.
// Units:   metres. Box2D stores float, so distances are exact to ~1e-6 m at the arena's scale.
#pragma once

#include "scene/scene.hpp"

#include <cstdint>
#include <memory>
#include <vector>

class b2World;
class b2Body;

namespace segman {

/// A set of body indices (bit i = Scene::bodies[i]); scenes have far fewer than 64 bodies.
using BodyMask = std::uint64_t;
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
};

class World {
 public:
  explicit World(const Scene& scene);
  ~World();
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  const Scene& scene() const { return scene_; }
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
  // `tolerance` (metres; 0 = any overlap).

  /// A disc of `radius` at `center` (the agent, or the agent with a different radius).
  bool disc_collides(const Vec2& center, double radius, BodyMask ignore = 0,
                     double tolerance = 0.0) const;
  /// Body `body` with its origin at `position` (the body itself is always ignored).
  bool body_collides(int body, const Vec2& position, BodyMask ignore = 0,
                     double tolerance = 0.0) const;
  /// An arbitrary rounded box in world coordinates (e.g. an inflated object-as-agent footprint).
  bool box_collides(const RoundedBox& box, BodyMask ignore = 0, double tolerance = 0.0) const;

  // ---- Signed distances: constraints of the trajectory optimization. ----
  /// Every wall/body shape (not in `ignore`) within `margin` of the disc, appended to `out`.
  void disc_proximities(const Vec2& center, double radius, BodyMask ignore, double margin,
                        std::vector<Proximity>& out) const;
  /// Every shape within `margin` of any part of `body` placed at `position`, appended to `out`
  /// (the body itself and bodies in `ignore` excluded). point_on_query lies on that body.
  void body_proximities(int body, const Vec2& position, BodyMask ignore, double margin,
                        std::vector<Proximity>& out) const;
  /// Signed distance from the disc to body `body` at its current position (closest part):
  /// the touch constraint of a grasp is disc_body_distance(...).distance == 0.
  Proximity disc_body_distance(const Vec2& center, double radius, int body) const;

  // ---- Stability (the paper's stableOn after a release). ----
  /// True when, with the bodies at `config` made dynamic and the agent as a static disc at
  /// config.agent, one Box2D step moves no body by more than `max_motion` metres (i.e. nothing
  /// overlaps enough for the solver to push it out). Does not change this world.
  bool is_stable(const Configuration& config, double max_motion = 1e-3) const;

 private:
  Scene scene_;
  std::unique_ptr<b2World> world_;
  std::vector<b2Body*> wall_bodies_;
  std::vector<b2Body*> movable_bodies_;
};

}  // namespace segman
