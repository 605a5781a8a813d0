// Closing the gap between the optimizer's checkpoints and a continuous motion: optimize, check
// the motion densely, add a checkpoint wherever it penetrates, optimize again.
//
// The optimizer only constrains the shape at its checkpoints (every step and every edge
// midpoint); the validator checks every centimetre. Rather than checking every centimetre inside
// the optimizer (5-20x more world queries per evaluation), the dense check runs once per solve
// and turns each penetrating edge into one more constraint at the first penetrating sample, the
// way TrajOpt-style planners add collision constraints lazily.
#pragma once

#include "optimization/k_order_program.hpp"

#include <string>
#include <vector>

namespace segman {

/// A part of a trajectory moved by one program shape: edges [first_edge, last_edge).
struct TrajectoryMotion {
  int first_edge = 0;
  int last_edge = 0;
  int shape = 0;  ///< KOrderProgram shape id used for the added checkpoints and the dense check
  /// The shape checked densely, when it differs from `shape` (e.g. a reach is checked against
  /// every body but optimized with the touched body excluded at the grasp step); -1: `shape`.
  int check_shape = -1;
  /// Checkpoints added on this edge may touch `relieved_body` (the final approach of a reach).
  int relieved_edge = -1;
  int relieved_body = -1;
};

struct RefinementOutcome {
  bool collision_free = false;  ///< every motion passed the dense check
  bool left_arena = false;      ///< the solver diverged: a point lies outside the arena
  /// The last run stopped with its constraints violated by more than
  /// KomoParameters::abandon_violation; no further run was tried.
  bool abandoned = false;
  int solver_runs = 0;
  int evaluations = 0;
  int last_nlopt_code = 0;
  SolverStatus last_status = SolverStatus::Converged;
  double last_violation = 0.0;  ///< largest constraint violation after the last run, metres
};

/// Runs program.optimize on `trajectory` and the dense check of every motion, then, at most
/// params.refinement_rounds more times (params.wall_clearance_rounds more while a wall-clearance
/// shortfall is among the sites, see find_penetrations):
///   - the solver stopped with its own constraints violated (> resolve_violation): run again
///     from its result, unless it stopped far from feasibility (> abandon_violation): give up;
///   - the solution left the arena (SQP diverged where pruned checkpoints did not hold it):
///     activate every checkpoint and start again from the initial guess;
///   - the dense check found penetrations: activate the pruned checkpoints around them and add
///     one at each penetrating sample and at the penetrating edge's 1/refinement_subdivision
///     points; start again from the initial guess when pruned ones had to come back (the
///     solver went where its constraints did not reach, e.g. to another grasp),
///     else from the solution and the augmented Lagrangian's multipliers (it only cut a corner
///     between checkpoints).
/// `trajectory` holds the final solution.
RefinementOutcome optimize_with_refinement(KOrderProgram& program, std::vector<Vec2>& trajectory,
                                           const std::vector<TrajectoryMotion>& motions,
                                           const World& world, const KomoParameters& params);

/// How the last run stopped, for reasons: "NLopt code N" for SLSQP, else the solver status.
std::string last_run_summary(const RefinementOutcome& outcome);

/// The dense check of one motion of `program`'s trajectory (see find_penetrations). Its wall time
/// is the run's TimeBreakdown::validation_s (time_breakdown/time_breakdown.hpp); the optimizer runs above go
/// through profiled_optimize.
std::vector<PenetrationSite> motion_penetrations(const KOrderProgram& program,
                                                 const std::vector<Vec2>& trajectory,
                                                 const TrajectoryMotion& motion,
                                                 const World& world, const KomoParameters& params);

}  // namespace segman
