// Every constant of the k-order trajectory optimization primitive (paper eq. 1; docs/design.md)
// in one place: cost weights, constraint margins, solver settings and the dense verdict.
#pragma once

namespace segman {

class ParameterVisitor;

/// Parameters of the KOMO-style (k = 2) optimization problems: pick, pick-and-place and path
/// smoothing. Values marked *ref* are those of the public reference implementation; the others
/// are this implementation's numerical choices, each explained.
struct KomoParameters {
  // ---- Cost: sum_t |w_2 (x_t - 2 x_{t-1} + x_{t-2})|^2 + |w_1 (x_t - x_{t-1})|^2 (eq. 1). ----
  // Weights multiply the residual before squaring (KOMO's convention); differences are in metres
  // per time step (no time scaling), with x_{-1} = x_0: the motion starts at rest.
  /// Order-2 control weight (squared accelerations), *ref* 1e-1.
  double acceleration_weight = 1e-1;
  /// Order-1 control weight (squared velocities), *ref* 1e-1. It keeps the steps evenly spaced,
  /// which keeps the per-step collision checkpoints meaningful.
  double velocity_weight = 1e-1;
  /// Weight of the soft positionDiff (carried object centre -> subgoal) used for obstacle
  /// relocation (paper IV-B.5), *ref* 1e1: the default of PickAndPlaceProblem::placement_weight.
  /// Residual in metres: stopping 1 cm short costs 1e-2, ~100x the control cost of a 0.5 m
  /// carry, so the object gets as close to the subgoal as the world allows.
  static constexpr double kReferencePlacementWeight = 1e1;

  // ---- Constraints. ----
  /// Required signed clearance at every optimizer checkpoint (agent vs walls/bodies, carried
  /// body vs walls/other bodies). The validator allows 1 mm penetration but checks every 1 cm
  /// while the optimizer only sees its checkpoints; 2 mm absorbs the chord sag between
  /// checkpoints (~h^2 / (8 rho) for checkpoint spacing h around a corner of radius rho).
  double collision_margin = 2e-3;
  /// Shapes farther than this from a checkpoint are not part of its constraint (metres). It must
  /// exceed one SQP step so that obstacles are seen before they are hit.
  double proximity_range = 0.15;
  /// Lazy constraints: a checkpoint whose clearance slack along the initial guess exceeds this
  /// (metres) starts inactive (see KOrderProgram::prune_checkpoints); the dense check revives it
  /// if the solution moves there. It must exceed the distance the solver typically moves a point.
  double checkpoint_activation = 0.1;
  /// Sharpness beta (1/m) of the soft-min that aggregates the signed distances d_i of one
  /// checkpoint into one smooth constraint, -1/beta log sum exp(-beta d_i). The soft-min never
  /// exceeds the true minimum (so it is conservative) and underestimates it by at most
  /// ln(n)/beta: 3.5 mm for two equally close shapes.
  double softmin_sharpness = 200.0;

  // ---- The solver. ----
  enum class Solver {
    Slsqp,                ///< NLopt LD_SLSQP on preconditioned variables (k_order_program.hpp)
    AugmentedLagrangian,  ///< KOMO's aula with sparse Gauss-Newton steps (augmented_lagrangian.hpp)
  };
  /// The augmented Lagrangian is the default (project): 4-40x faster per pick-and-place than
  /// SLSQP on the micro-benchmark, and on the 15 tasks (seeds 1-10) as many solved runs with no
  /// more PnPs on the mean (measured: docs/CHANGELOG.md).
  Solver solver = Solver::AugmentedLagrangian;

  // ---- SLSQP (see k_order_program.hpp for why) and the tolerances both solvers meet. ----
  /// Absolute tolerance of the equality constraints (touch, hard positionDiff), metres.
  double equality_tolerance = 1e-6;
  /// Absolute tolerance of the collision inequalities, metres.
  double inequality_tolerance = 1e-6;
  /// Relative decrease of the cost between two feasible SQP iterations below which the solver
  /// stops. The cost is secondary to feasibility here, so a loose value saves iterations.
  double cost_tolerance = 1e-4;
  /// Evaluation budget of one SLSQP run (an evaluation = cost + all constraints at one point).
  /// Feasible pick-and-places on the reference scenes need a median of 4 and a 90th percentile
  /// of 14 evaluations; a run that needs more is almost always heading for an infeasible point,
  /// and SLSQP's dense QP makes every further evaluation cost ~0.5 ms at 20 slices.
  int max_evaluations = 40;
  /// ... for a program of up to this many steps (a pick-and-place at the reference's 20 slices
  /// per phase). A longer one gets proportionally fewer, but at least min_evaluations: one SLSQP
  /// evaluation at 2 x 30 steps costs ~3x, at 2 x 50 ~10x one at 2 x 20, and on Maze Hard
  /// (seeds 1-10) the feasible programs of 56-64 steps needed at most 14 evaluations while the
  /// runs that used up 40 took 48% of all optimization time and never led to a feasible result.
  int budget_steps = 40;
  int min_evaluations = 15;

  /// The evaluation budget of one SLSQP run of a program with `steps` steps (see above).
  int evaluation_budget(int steps) const {
    if (steps <= budget_steps) return max_evaluations;
    const int scaled = max_evaluations * budget_steps / steps;
    return scaled > min_evaluations ? scaled : min_evaluations;
  }
  // ---- The augmented Lagrangian (augmented_lagrangian.hpp); this project's choices. ----
  /// Initial penalty mu (1/m^2 of cost units): 2 mu = 200 is ~1000x the cost Hessian's diagonal
  /// (~0.16), so the first Newton step already lands near the linearised constraints.
  double al_initial_penalty = 1e2;
  /// mu is multiplied by this when an outer iteration did not shrink the violation enough ...
  double al_penalty_growth = 10.0;
  /// ... i.e. to below this fraction of the previous one (the multiplier update alone then
  /// converges too slowly) ...
  double al_stall_ratio = 0.25;
  /// ... up to this: beyond, H = H_f + 2 mu J^T J is too ill-conditioned for the line search.
  double al_max_penalty = 1e6;
  /// Give up (status Stalled) when, after the first outer iteration, the violation is above
  /// abandon_violation and above this fraction of the previous outer iteration's: the caller
  /// abandons such runs anyway, and infeasible problems are the common case in Phase I.
  double al_abandon_ratio = 0.5;
  /// Constraint evaluations of one run (each trial point of the line search is one). The Newton
  /// system costs O(T), so unlike SLSQP's the budget does not shrink with the program's length.
  int al_max_evaluations = 40;
  /// Outer (multiplier) iterations of one run, a bound for runs that stop moving.
  int al_outer_iterations = 20;
  /// Gauss-Newton steps per outer iteration, at most ...
  int al_newton_steps = 4;
  /// ... ended early by a step shorter than this (metres, the largest coordinate): the
  /// equalities must hold to 1e-6 m, so the multipliers have to be updated from steps this fine.
  double al_step_tolerance = 1e-7;
  /// Rounds of the Newton step that add the collision rows the step would violate to its model
  /// (augmented_lagrangian.cpp, newton_direction); each costs one sparse factorisation only.
  int al_model_rounds = 5;
  /// An inner minimisation ends when the undamped Newton step promises to lower L by less than
  /// this fraction: the promise is ~2 (L - L*), and along the cost's flattest directions a
  /// looser value (1e-6, or SLSQP's cost_tolerance 1e-4) leaves steps ~1e-4 m off the optimum.
  double al_decrease_tolerance = 1e-8;
  /// How precisely a constraint value is known, metres: Box2D computes distances in float, one
  /// float step at the shapes' scale is 1.2e-7 m (narrow_phase.hpp), and a distance between two
  /// rounded positions is off by up to two. L is then known to this times the sum of the rows'
  /// weights |dL/dc|; a step refused although both its promise and its actual change of L are
  /// below that is refused by rounding, and the inner minimisation ends there instead of
  /// raising the damping for nothing.
  double al_value_resolution = 2.4e-7;
  /// Levenberg-Marquardt damping of the Newton matrix's diagonal (cost units per m^2): the
  /// smallest, which only keeps H positive definite where rows are degenerate ...
  double al_damping = 1e-6;
  /// ... the first step's: along the cost's flattest directions (eigenvalues ~1e-5) the undamped
  /// step of a 20-slice pick-and-place is ~1 m, far beyond where the linearised touch holds ...
  double al_initial_damping = 1e-2;
  /// ... multiplied by this after a rejected step (the next trial is shorter) ...
  double al_damping_increase = 10.0;
  /// ... and by this after an accepted one (the next step may be longer).
  double al_damping_decrease = 0.2;
  /// Armijo constant of the sufficient-decrease test of a step on L (the usual 1e-2: accept
  /// nearly any decrease that the Gauss-Newton model predicts).
  double al_armijo = 1e-2;
  /// Trials (each one constraint evaluation) of one Newton step before its outer iteration stops.
  int al_line_search_steps = 6;

  /// A run that ends with a constraint violated by more than this (metres) is run again from its
  /// result (counted as a refinement round) ...
  double resolve_violation = 1e-4;
  /// ... unless the violation exceeds this (metres): then the problem is given up. On Maze Hard,
  /// Wall and Maze Easy (seeds 2-4, 1), 120 of 121 feasible pick-and-places ended their first run
  /// within 3 mm of feasibility; runs that end centimetres away are heading for an infeasible
  /// point, and running them again cost 40% of all optimization time.
  double abandon_violation = 0.03;
  /// An attempt whose initial guess (the rigid carry along the object path) has the agent and
  /// the carried object penetrating something by more than this (metres) is not started: the
  /// solver would have to move the carry by a body width. On the same runs, the deepest initial
  /// penetration among 121 feasible attempts was 0.16 m; skipping the deeper ones saved 45% of
  /// the optimization time.
  double max_initial_penetration = 0.2;
  /// After a run, the trajectory is checked densely; where the motion between two checkpoints
  /// penetrates, checkpoints are added there and the solver runs again from its last solution,
  /// at most this many times.
  int refinement_rounds = 2;
  /// A penetrating edge gets a checkpoint at its first penetrating sample and at every
  /// 1/refinement_subdivision of its length (project: 4). One checkpoint alone let the solution
  /// slide along the edge and cut the corner a little further on, round after round: carrying
  /// around the end of a wall, the augmented Lagrangian needed 5 rounds with one checkpoint per
  /// penetration and 1 with quarter points (pick_and_place_test.cpp, the divider).
  int refinement_subdivision = 4;

  // ---- The verdict: checked densely, not taken from the optimizer's flag. ----
  /// Spacing of the dense check along every motion, metres (the validator uses 1 cm).
  double check_step = 5e-3;
  /// Largest accepted penetration in the dense check (validator: 1 mm).
  double penetration_tolerance = 5e-4;
  /// Smallest distance every motion keeps from every wall, metres, checked exactly along each
  /// edge (manipulation_plan/clearance.hpp), not at the samples: a zero or negative distance to a
  /// wall is a collision, whatever the validator's tolerance allows. A wall the motion starts
  /// closer to (a given start) keeps that start's distance instead. Where the exact check finds an
  /// edge too close, the refinement adds checkpoints there as for a penetration. 1 mm, half the
  /// checkpoints' collision_margin: the chord between two checkpoints sags less than that almost
  /// everywhere (docs/clearance.md). This project's choice.
  double wall_clearance = 1e-3;
  /// Rounds of the refinement beyond refinement_rounds while a wall-clearance shortfall is among
  /// the sites: the checkpoints at a shortfall's closest point move the chord there, and the next
  /// chords may fall short (or cut the corner) a little further on. 2: carrying round the end of
  /// a wall, the augmented Lagrangian needed 4 rounds in all (wall_clearance_test.cpp). This
  /// project's choice.
  int wall_clearance_rounds = 2;
  /// touch: |agent-object signed distance| at the grasp (validator: 1 mm).
  double touch_tolerance = 5e-4;
  /// Hard positionDiff: |carried object centre - subgoal| at the last step, metres.
  double placement_tolerance = 1e-3;

  // ---- The problems. ----
  /// Slices per phase of pick-and-place, *ref* 20 at granularity level 0 (then 30 and 50): the
  /// default of PickAndPlaceProblem::slices.
  static constexpr int kReferenceSlices = 20;
  /// Tries of the pick problem, the later ones from random initial states (*ref* K = 3-4).
  int pick_tries = 3;
  /// Draws of a random initial grasp until one is collision-free (see random_grasp).
  int random_grasp_draws = 16;
  /// Extra attempts of a failed pick-and-place from the next best grasp sides (*ref* K = 2 more:
  /// this one, then the random restart below).
  int pick_and_place_retries = 1;
  /// One more attempt after those, from a random grasp with noise on the path, when the caller
  /// passes a random generator (*ref*: yes). Off: on Maze Hard, Wall, Maze Easy and O-Room
  /// (seeds 1-10) random restarts succeeded 5 times in 890 and took 30% of the optimization time;
  /// retries from the next grasp side succeeded 45 times in 935.
  bool random_restart = false;
  /// An agent within this distance of the object already holds it (metres; the validator's
  /// touch tolerance): pick-and-place tries its current grasp first.
  double holding_distance = 1e-3;
  /// Directions around the object sampled for touch points when no side candidate fits both ends
  /// of a hard carry (1 degree apart: ~7 mm along a side 0.38 m from the centre, finer than the
  /// few centimetres of room a corridor may leave beside the object).
  int touch_samples = 360;
  /// A grasp is a pull when the direction from the object to it is within this cosine of the
  /// carry's direction (0.5: within 60 degrees ahead); pulls are ranked after pushes.
  double pull_cosine = 0.5;
  /// Clearance of the initial reach guess from the object when it has to go around it (metres).
  double reach_detour_clearance = 0.02;
  /// Standard deviation of the noise added to the interior of a random initialisation, metres.
  double random_initialisation_noise = 0.03;
  /// Path smoothing: target spacing of the optimized steps along the RRT path, metres (~2 RRT
  /// steps of 3 cm; coarser steps cut the corners of tight passages too deeply to repair) ...
  double smoothing_step = 0.05;
  /// ... at least this many steps for a whole path ...
  int smoothing_min_steps = 4;
  /// ... optimized in windows of at most this many steps (1 m at 5 cm, 2 x 19 variables) ...
  int smoothing_window_steps = 20;
  /// ... in this many passes, each with the window boundaries shifted by 1/passes of a window
  /// (the second pass smooths across the first one's fixed window ends).
  int smoothing_passes = 2;
};

/// The field table (parameter_table/parameter_table.hpp).
void visit_parameters(KomoParameters& p, ParameterVisitor& v);

}  // namespace segman
