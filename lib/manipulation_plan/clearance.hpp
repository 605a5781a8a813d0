// The clearance of a plan: how close, along its whole continuous motion, the agent and every body
// it carries come to the walls and to the bodies it does not hold (docs/clearance.md).
//
// Every shape is convex (a rounded box, a disc, a convex polygon with a skin) and nothing
// rotates, so the signed distance between a moving shape and a fixed one is the signed distance
// of the moving shape's reference point (the agent's centre) to their configuration-space
// obstacle, the Minkowski sum fixed + (-moving): again a convex core grown by a skin (a rounded
// box when both are axis-aligned). Along one edge of a plan (the agent moving on a straight line
// between two vertices) that distance is a convex, piecewise smooth function whose minimum is
// found exactly, not at samples: where the edge misses the obstacle's core the minimum is attained
// at an endpoint of the edge or at the projection of a core vertex; where it crosses it, at one
// of the finitely many kinks of the depth (segment_clearance). Distances follow the
// World's convention (positive = gap, negative = penetration depth), so a clearance here and a
// depth the validator reports are the same number.
//
// Contact, not clearance: the agent touches a body where it grasps it (the last point of the
// segment before a transfer of that body) and where it releases it (the first point of the
// segment after). In those two segments the agent-body pair is a contact when the motion never
// comes closer to the body than at that grasp or release point (to 1 um); it is then counted as a
// contact, and its distance is not a clearance. Otherwise (the agent presses into the body before
// reaching the grasp) the pair counts like any other. The body the agent carries is never a
// clearance of the agent's during the transfer.
#pragma once

#include "manipulation_plan/plan.hpp"
#include "scene/scene.hpp"

#include <limits>
#include <string>
#include <vector>

namespace segman {

/// The configuration-space obstacle of `moving` (relative to the reference point) against
/// `fixed` (world frame): fixed + (-moving).
RoundedBox configuration_obstacle(const RoundedBox& fixed, const RoundedBox& moving);

/// Signed distance of point `p` to `box` (negative inside: the depth to its nearest side).
double signed_distance(const Vec2& p, const RoundedBox& box);

/// The smallest signed distance of a point moving on the straight segment a-b to `box`: exact
/// (convex, piecewise smooth; see above), not sampled.
double segment_clearance(const Vec2& a, const Vec2& b, const RoundedBox& box);

/// The smallest signed distance of the polyline `path` to `box`; edges whose bounding box lies
/// at least `cap` from the box's are skipped, so the result is exact when below `cap` and
/// otherwise only known to be >= cap (then `cap` is returned).
double path_clearance(const std::vector<Vec2>& path, const RoundedBox& box,
                      double cap = std::numeric_limits<double>::infinity());

/// One configuration-space obstacle of a segment: one part of the moving shape (the agent's disc,
/// or a part of the carried body) against one fixed shape (a wall, or a part of a body the segment
/// does not carry, where the segment finds it).
struct SegmentObstacle {
  RoundedBox obstacle;
  bool wall = false;     ///< against a wall (else against a body)
  int index = -1;        ///< the wall's index in Scene::walls, or the body's in Scene::bodies
  int moving_part = -1;  ///< -1: the agent's disc; else the carried body's part
};

/// The shapes `segment` moves, relative to the agent's centre: the agent's disc, then for a
/// transfer the carried body's parts at the segment's offset (a body the scene does not have:
/// the agent alone).
std::vector<RoundedBox> moving_shapes(const Scene& scene, const Segment& segment);

/// The obstacles of `segment` when it starts in `before`: for each moving part (the agent first,
/// then the carried body's parts at the segment's offset) every wall, then every other body's
/// parts. A transfer of a body the scene does not have moves the agent alone.
std::vector<SegmentObstacle> segment_obstacles(const Scene& scene, const Configuration& before,
                                               const Segment& segment);

/// Segment k's contact body candidates: the bodies it grasps at its end (segment k + 1 is their
/// transfer) or releases at its start (segment k - 1 is their transfer); -1 where there is none.
struct ContactBodies {
  int grasped = -1;   ///< the agent touches it at the segment's last point
  int released = -1;  ///< the agent touches it at the segment's first point
};
ContactBodies contact_bodies(const Scene& scene, const Plan& plan, std::size_t k);

/// A plan's clearance. Distances in metres; +infinity when there is nothing of that kind.
struct PlanClearance {
  /// Smallest signed distance of the agent or a carried body to any wall, along the whole plan.
  double walls_m = std::numeric_limits<double>::infinity();
  /// Smallest signed distance of the agent or a carried body to a body it does not hold
  /// (contacts excepted, see above).
  double bodies_m = std::numeric_limits<double>::infinity();
  int contacts = 0;  ///< agent-body pairs counted as a grasp or release contact
  /// Where each minimum is: segment index and a description ("agent, wall 'w3'").
  int walls_segment = -1;
  int bodies_segment = -1;
  std::string walls_pair;
  std::string bodies_pair;

  double smallest() const { return walls_m < bodies_m ? walls_m : bodies_m; }
};

/// The clearance of `plan` on `scene` (the plan is replayed as the validator does: bodies move
/// only at the release of their transfer). A plan the validator rejects still has a clearance.
PlanClearance plan_clearance(const Scene& scene, const Plan& plan);

/// The smallest signed distance of the agent polyline `path` to each of `obstacles`, each capped
/// at `cap` (path_clearance): element i belongs to obstacles[i].
std::vector<double> obstacle_clearances(const std::vector<SegmentObstacle>& obstacles,
                                        const std::vector<Vec2>& path, double cap);

}  // namespace segman
