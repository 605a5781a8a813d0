// The field table of KomoParameters (parameter_table/parameter_table.hpp).
#include "optimization/komo_parameters.hpp"

#include "parameter_table/parameter_table.hpp"

namespace segman {

void visit_parameters(KomoParameters& p, ParameterVisitor& v) {
  using S = ParameterSource;
  const ParameterRange nonneg = at_least(0.0), pos = greater_than(0.0);
  v.field("acceleration_weight", p.acceleration_weight, {"1/step^2", S::Reference, nonneg, "order-2 control weight of eq. 1 (squared accelerations)"});
  v.field("velocity_weight", p.velocity_weight, {"1/step", S::Reference, nonneg, "order-1 control weight (squared velocities): keeps the steps evenly spaced"});
  v.field("collision_margin", p.collision_margin, {"m", S::Project, nonneg, "clearance required at every checkpoint: absorbs the chord sag between checkpoints"});
  v.field("proximity_range", p.proximity_range, {"m", S::Project, pos, "shapes farther than this from a checkpoint are not in its constraint (> one SQP step)"});
  v.field("checkpoint_activation", p.checkpoint_activation, {"m", S::Project, nonneg, "a checkpoint with more slack than this along the guess starts inactive (lazy constraints)"});
  v.field("softmin_sharpness", p.softmin_sharpness, {"1/m", S::Project, pos, "beta of the soft-min over one checkpoint's distances (underestimates by <= ln(n)/beta)"});
  choice_field(v, "solver", p.solver, {{"al", KomoParameters::Solver::AugmentedLagrangian}, {"slsqp", KomoParameters::Solver::Slsqp}}, {"", S::Project, any_value(), "optimizer of the k-order programs: augmented Lagrangian (4-40x faster) or NLopt SLSQP"});
  v.field("equality_tolerance", p.equality_tolerance, {"m", S::Project, pos, "absolute tolerance of the equality constraints (touch, hard positionDiff)"});
  v.field("inequality_tolerance", p.inequality_tolerance, {"m", S::Project, pos, "absolute tolerance of the collision inequalities"});
  v.field("cost_tolerance", p.cost_tolerance, {"1", S::Project, pos, "SLSQP stops when the cost decreases by less than this (relative)"});
  v.field("max_evaluations", p.max_evaluations, {"count", S::Project, at_least(1), "SLSQP evaluation budget of a program of up to budget_steps steps"});
  v.field("budget_steps", p.budget_steps, {"count", S::Project, at_least(1), "longer programs get proportionally fewer SLSQP evaluations ..."});
  v.field("min_evaluations", p.min_evaluations, {"count", S::Project, at_least(1), "... but at least this many"});
  v.field("al_initial_penalty", p.al_initial_penalty, {"1/m^2", S::Project, pos, "augmented Lagrangian: initial penalty mu (~1000x the cost Hessian's diagonal)"});
  v.field("al_penalty_growth", p.al_penalty_growth, {"1", S::Project, greater_than(1.0), "mu grows by this when the violation did not shrink enough"});
  v.field("al_stall_ratio", p.al_stall_ratio, {"1", S::Project, between(0.0, 1.0), "'enough': below this fraction of the previous violation"});
  v.field("al_max_penalty", p.al_max_penalty, {"1/m^2", S::Project, pos, "mu's cap: beyond it the Newton matrix is too ill-conditioned"});
  v.field("al_abandon_ratio", p.al_abandon_ratio, {"1", S::Project, between(0.0, 1.0), "give up when the violation stays above this fraction of the previous one"});
  v.field("al_max_evaluations", p.al_max_evaluations, {"count", S::Project, at_least(1), "constraint evaluations of one augmented-Lagrangian run"});
  v.field("al_outer_iterations", p.al_outer_iterations, {"count", S::Project, at_least(1), "multiplier iterations of one run"});
  v.field("al_newton_steps", p.al_newton_steps, {"count", S::Project, at_least(1), "Gauss-Newton steps per outer iteration"});
  v.field("al_step_tolerance", p.al_step_tolerance, {"m", S::Project, pos, "an inner minimisation ends on a step shorter than this"});
  v.field("al_model_rounds", p.al_model_rounds, {"count", S::Project, at_least(1), "rounds adding violated collision rows to one Newton step's model"});
  v.field("al_decrease_tolerance", p.al_decrease_tolerance, {"1", S::Project, pos, "an inner minimisation ends when the step promises less than this fraction of L"});
  v.field("al_value_resolution", p.al_value_resolution, {"m", S::Project, nonneg, "precision of a constraint value (two float steps of Box2D)"});
  v.field("al_damping", p.al_damping, {"1/m^2", S::Project, pos, "smallest Levenberg-Marquardt damping"});
  v.field("al_initial_damping", p.al_initial_damping, {"1/m^2", S::Project, pos, "damping of the first step (the cost's flattest directions)"});
  v.field("al_damping_increase", p.al_damping_increase, {"1", S::Project, greater_than(1.0), "damping factor after a rejected step"});
  v.field("al_damping_decrease", p.al_damping_decrease, {"1", S::Project, between(0.0, 1.0), "damping factor after an accepted step"});
  v.field("al_armijo", p.al_armijo, {"1", S::Project, between(0.0, 1.0), "Armijo constant of the sufficient-decrease test"});
  v.field("al_line_search_steps", p.al_line_search_steps, {"count", S::Project, at_least(1), "trials of one Newton step"});
  v.field("resolve_violation", p.resolve_violation, {"m", S::Project, nonneg, "a run ending with more violation than this is run again from its result ..."});
  v.field("abandon_violation", p.abandon_violation, {"m", S::Project, nonneg, "... unless it exceeds this: then the problem is given up"});
  v.field("max_initial_penetration", p.max_initial_penetration, {"m", S::Project, nonneg, "an attempt whose initial guess penetrates deeper is not started"});
  v.field("refinement_rounds", p.refinement_rounds, {"count", S::Project, at_least(0), "dense-check rounds that add checkpoints where the motion penetrates"});
  v.field("refinement_subdivision", p.refinement_subdivision, {"count", S::Project, at_least(1), "checkpoints per penetrating edge in those rounds"});
  v.field("check_step", p.check_step, {"m", S::Project, pos, "spacing of the dense check of every motion (validator: 1 cm)"});
  v.field("penetration_tolerance", p.penetration_tolerance, {"m", S::Project, nonneg, "largest penetration the dense check accepts (validator: 1 mm)"});
  v.field("wall_clearance", p.wall_clearance, {"m", S::Project, nonneg, "smallest distance every motion keeps from every wall, exact along each edge"});
  v.field("wall_clearance_rounds", p.wall_clearance_rounds, {"count", S::Project, at_least(0), "refinement rounds beyond refinement_rounds while a wall-clearance shortfall is among the sites"});
  v.field("touch_tolerance", p.touch_tolerance, {"m", S::Project, nonneg, "|agent-object distance| at a grasp (validator: 1 mm)"});
  v.field("placement_tolerance", p.placement_tolerance, {"m", S::Project, nonneg, "hard positionDiff: object centre to subgoal at the last step"});
  v.field("pick_tries", p.pick_tries, {"count", S::Reference, at_least(1), "tries of the pick problem, later ones from random initial states (K = 3-4)"});
  v.field("random_grasp_draws", p.random_grasp_draws, {"count", S::Project, at_least(1), "draws of a random initial grasp until one is collision-free"});
  v.field("pick_and_place_retries", p.pick_and_place_retries, {"count", S::Reference, at_least(0), "extra attempts of a failed pick-and-place from the next grasp sides"});
  v.field("random_restart", p.random_restart, {"bool", S::Project, any_value(), "one more attempt from a random grasp (reference: yes; off: 5 successes in 890)"});
  v.field("holding_distance", p.holding_distance, {"m", S::Project, nonneg, "an agent this close to the object holds it already"});
  v.field("touch_samples", p.touch_samples, {"count", S::Project, at_least(4), "directions sampled for touch points when no side fits (1 degree apart)"});
  v.field("pull_cosine", p.pull_cosine, {"1", S::Project, between(-1.0, 1.0), "a grasp within this cosine of the carry direction is a pull (ranked after pushes)"});
  v.field("reach_detour_clearance", p.reach_detour_clearance, {"m", S::Project, nonneg, "clearance of the reach guess that goes around the object"});
  v.field("random_initialisation_noise", p.random_initialisation_noise, {"m", S::Project, nonneg, "noise on the interior of a random initialisation (std deviation)"});
  v.field("smoothing_step", p.smoothing_step, {"m", S::Project, pos, "path smoothing: spacing of the optimized steps (~2 RRT steps)"});
  v.field("smoothing_min_steps", p.smoothing_min_steps, {"count", S::Project, at_least(2), "path smoothing: at least this many steps per path"});
  v.field("smoothing_window_steps", p.smoothing_window_steps, {"count", S::Project, at_least(2), "path smoothing: steps per optimized window"});
  v.field("smoothing_passes", p.smoothing_passes, {"count", S::Project, at_least(1), "path smoothing: passes, window boundaries shifted between them"});
}

}  // namespace segman
