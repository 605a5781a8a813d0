// The no-penetration constraint of the trajectory optimization (paper: stableOn / collisions):
// what moves along a trajectory, its smooth clearance to the world with gradients, and the dense
// check that decides whether a motion really is collision-free.
#pragma once

#include "optimization/komo_parameters.hpp"
#include "world/world.hpp"

#include <vector>

namespace segman {

/// What travels with a trajectory point p: the agent disc centred on p and/or a body whose origin
/// is at p + body_offset (a carried body, or a body moving alone as in object-as-agent space).
struct MovingShape {
  double disc_radius = 0.0;  ///< > 0: the agent disc at p
  int body = -1;             ///< >= 0: this body moves with p (never collides with the disc)
  Vec2 body_offset = Vec2::Zero();
  BodyMask ignore = 0;   ///< world bodies this shape may pass through
  double clearance = 0.0;  ///< extra clearance beyond the margin (e.g. an inflated footprint)

  /// The agent alone (a transit); `ignore` are passable bodies.
  static MovingShape agent(double radius, BodyMask ignore = 0);
  /// The agent carrying `body` rigidly with its origin at agent + offset (a transfer).
  static MovingShape carrying(double radius, int body, const Vec2& offset, BodyMask ignore = 0);
  /// `body` moving alone with its origin at p, kept `clearance` away from everything.
  static MovingShape object(int body, double clearance = 0.0, BodyMask ignore = 0);

  /// Bodies the disc does not collide with (the carried body included).
  BodyMask disc_ignore() const;
};

/// Smooth signed clearance of a MovingShape: the soft-min of the signed distances to every wall
/// and body within KomoParameters::proximity_range, each reduced by the clearance it must keep.
/// Aggregating all shapes of one checkpoint into one value gives NLopt a fixed number of
/// constraints (one per checkpoint) whatever the number of nearby shapes; the soft-min is smooth
/// where the closest shape changes (a plain min has a kink there that makes SQP zig-zag) and
/// never exceeds the true minimum, so "soft-min >= margin" implies "every distance >= margin".
/// Not thread-safe: it owns a reusable proximity buffer.
class ClearanceModel {
 public:
  ClearanceModel(const World& world, const KomoParameters& params);

  /// Gradient of a clearance value with respect to the trajectory point and to the body offset.
  struct Gradient {
    Vec2 point = Vec2::Zero();
    Vec2 offset = Vec2::Zero();
  };

  /// Clearance slack of `shape` at `point` with the body (if any) at point + `offset` (offset
  /// replaces shape.body_offset, so that an optimizer can treat it as a variable):
  ///   softmin_i (d_i - required_i),  required_i = collision_margin + shape.clearance,
  /// over the nearby walls/bodies i; the constraint is slack >= 0. Distances to `relieved_body`
  /// (if >= 0) only require shape.clearance (no margin): the agent's final approach to the object
  /// it is about to touch. With nothing in range the slack is proximity_range (gradient zero).
  double evaluate(const MovingShape& shape, const Vec2& point, const Vec2& offset,
                  int relieved_body, Gradient* gradient);

 private:
  const World& world_;
  const KomoParameters& params_;
  std::vector<Proximity> proximities_;
  // Soft-min terms of the current evaluation: (d_i - required_i, gradient, on the body?).
  struct Term {
    double value;
    Vec2 normal;
    bool on_body;
  };
  std::vector<Term> terms_;
};

/// The first point of one polyline edge where a moving shape penetrates something.
struct PenetrationSite {
  int edge = -1;     ///< the motion from point[edge] to point[edge + 1]
  double s = 0.0;    ///< interpolation parameter in [0, 1] along that edge
  /// The edge penetrates nothing beyond the tolerance but comes closer to a wall than the wall
  /// clearance (find_penetrations): at s, its closest point.
  bool shortfall = false;
};

/// The dense check (the verdict of every problem here): samples every edge of `path` in
/// [first_edge, last_edge) at most `check_step` apart (both ends included) and reports, for each
/// edge where `shape` penetrates a wall or a non-ignored body by more than the tolerance, the
/// first such sample (see is_free). Where no sample penetrates and `wall_clearance` > 0, the edge
/// is then checked exactly against every wall (manipulation_plan/clearance.hpp: the distance
/// along an edge is convex, its minimum is found in closed form): an edge that comes closer to a
/// wall than wall_clearance, or than the motion's first point path[first_edge] already is to that
/// wall where that is smaller, is reported at its closest point. Empty = the motion is
/// collision-free to the tolerance and keeps the wall clearance.
std::vector<PenetrationSite> find_penetrations(const World& world, const MovingShape& shape,
                                               const std::vector<Vec2>& path, int first_edge,
                                               int last_edge, double check_step, double tolerance,
                                               double wall_clearance = 0.0);

/// True when every edge of `path` keeps `shape` at least `clearance` from every wall, or the
/// path's first point's distance to that wall where smaller: exactly, the wall rule of
/// find_penetrations (bodies are not looked at).
bool path_keeps_wall_clearance(const World& world, const MovingShape& shape,
                               const std::vector<Vec2>& path, double clearance);

/// True when `shape` at `point` (its body, if any, at point + shape.body_offset) keeps at least
/// `clearance` from every wall (bodies are not looked at).
bool keeps_wall_clearance(const World& world, const MovingShape& shape, const Vec2& point,
                          double clearance);

/// True when `shape` at `point` penetrates nothing beyond `tolerance` and, when shape.clearance
/// > 0, keeps that clearance (less the tolerance) from everything.
bool is_free(const World& world, const MovingShape& shape, const Vec2& point, double tolerance);

}  // namespace segman
