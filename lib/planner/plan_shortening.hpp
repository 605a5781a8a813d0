// Shortening a solved plan's motions: the path simplification every motion-planning benchmark
// applies after planning (OMPL's PathSimplifier), here for a manipulation plan, the same for
// every planner. docs/design.md, "Plan quality".
//
// Each transit and each carry is replaced by the shortest path of its moving shape (the agent's
// disc; the agent with the body it holds, rigidly) between the same endpoints, in the
// configuration it moves in (motion/shortest_path.hpp: the visibility graph of the
// configuration-space obstacles), that keeps a clearance margin: every configuration-space
// obstacle is grown by the margin, or by the segment's own clearance to it where that is smaller
// (manipulation_plan/clearance.hpp, exact along the path), and enclosed by a polygon, so the new
// path never comes closer to a wall or a body than the margin, and never closer than the
// planner's own path already was where that was below it (docs/clearance.md). Where no such
// path is found, the planner's own path is pulled taut under the same exact clearances. The new path is
// kept only if its exact clearance to every obstacle confirms that, if the validator's own rules
// accept the segment from where the plan stands (plan/validator.hpp, validate_continuation), and
// if it is shorter; otherwise the segment keeps its path. Endpoints do not move, so every body
// ends where it did, the goal object included, and the PnP count is the same. Since each accepted
// segment is validated from the configuration the plan reaches before it, and the configurations
// between segments do not change, the plan stays valid as a whole.
#pragma once

#include "motion/shortest_path.hpp"
#include "manipulation_plan/plan.hpp"
#include "planner/planner.hpp"
#include "scene/scene.hpp"

namespace segman {

class ParameterVisitor;

/// The parameters of the shortening. Not part of the paper or the reference: this project's.
struct PlanShorteningParameters {
  /// Whether solved plans are shortened at all (`--no-shortening` turns it off).
  bool enabled = true;
  /// The clearance margin, metres (`--clearance`): a shortened path keeps at least this from
  /// every wall and every body it does not hold, or the planner's own clearance to it where that
  /// was smaller. 5 mm: docs/clearance.md gives the measurements that chose it. This project's.
  double clearance_m = 5e-3;
  /// How each candidate path is searched: the obstacles, grown by what each must keep, enclosed
  /// by polygons of 0.5 mm sagitta (ShortestPathParameters::clearance_keeping).
  ShortestPathParameters search = ShortestPathParameters::clearance_keeping();
  /// The sagitta of a second search when the first finds no shorter path that keeps every
  /// clearance, metres: its polygons stick out of the grown corners ten times less, opening gaps
  /// between two corners that the planner's path squeezed through. 0.05 mm (about three times
  /// the vertices of the first search). This project's.
  double fine_sag_m = 5e-5;
  /// A candidate must be at least this much shorter than the segment's path to be validated and
  /// kept, metres: below a millimetre the validation costs more than the path gains.
  double min_gain_m = 1e-3;
  /// When neither search finds a path (the planner's path squeezes through a pinch where it keeps
  /// exactly what it must from two facing obstacles: their grown boxes touch there, and no
  /// polygon path passes), the planner's own path is pulled taut instead: densified to at most
  /// this spacing, metres, shortcut greedily and its bends moved towards their neighbours' chord,
  /// every edge checked exactly against what each obstacle must keep. 2 cm: finer than the
  /// Bi-RRT's 3 cm range. This project's choice.
  double taut_step_m = 0.02;
  /// Rounds of moving the bends of the taut path (each a bisection per bend) ...
  int taut_rounds = 8;
  /// ... in each of this many passes of shortcut and bend moves (the moved bends open new
  /// shortcuts). This project's choices.
  int taut_passes = 3;
};
/// The field table (parameter_table/parameter_table.hpp).
void visit_parameters(PlanShorteningParameters& p, ParameterVisitor& v);

/// What a shortening did.
struct ShorteningCounts {
  int segments = 0;   ///< segments with a path that bends (more than two points)
  int shorter = 0;    ///< of them with a shorter candidate path
  int too_close = 0;  ///< of those, refused because their exact clearance fell short
  int accepted = 0;   ///< of those, accepted by the validator and so replaced
  double before_m = 0.0;  ///< the agent's path length before ...
  double after_m = 0.0;   ///< ... and after
};

/// Shortens every segment of `plan` (valid for `scene`) in place, in plan order, until the
/// deadline (the rest keep their paths).
ShorteningCounts shorten_plan(const Scene& scene, Plan& plan, const PlanShorteningParameters& parameters,
                              const Deadline& deadline);

}  // namespace segman
