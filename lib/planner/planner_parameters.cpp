// The field tables of the planners' own parameter structs (parameter_table/parameter_table.hpp):
// SeGMan's, the baselines', plan shortening's. The primitives' tables are in their libraries.
#include "motion/bottlenecks.hpp"
#include "motion/shortest_path.hpp"
#include "parameter_table/parameter_table.hpp"
#include "planner/baselines/hmap_planner.hpp"
#include "planner/baselines/levit_planner.hpp"
#include "planner/plan_shortening.hpp"
#include "planner/segman_parameters.hpp"

namespace segman {

void visit_parameters(SegmanParameters& p, ParameterVisitor& v) {
  using S = ParameterSource;
  const ParameterRange nonneg = at_least(0.0), pos = greater_than(0.0);
  const auto levels = SegmanParameters::kGranularityLevels;
  // Phase I (paper IV-A)
  choice_field(v, "subgoal_policy", p.subgoal_policy, {{"adaptive", SubgoalPolicy::Adaptive}, {"every_waypoint", SubgoalPolicy::EveryWaypoint}}, {"", S::Paper, any_value(), "Algorithm 1's adaptive subgoals, or (ablation) every waypoint in order: a fixed granularity"});
  v.field("step_increment_threshold", p.step_increment_threshold, {"count", S::Reference, at_least(1), "theta of Algorithm 1: feasible subgoals in a row before the step doubles"});
  v.list("subgoal_spacing", p.subgoal_spacing.data(), levels, {"m", S::Project, pos, "arc length between subgoals of the resampled object path, per granularity level"});
  v.list("slices", p.slices.data(), levels, {"count", S::Reference, at_least(2), "steps per phase of a pick-and-place, per granularity level"});
  v.field("slice_step", p.slice_step, {"m", S::Project, pos, "a short pick-and-place gets one step per this much of its longer motion ..."});
  v.field("min_slices", p.min_slices, {"count", S::Project, at_least(2), "... but at least this many"});
  v.field("max_outer_iterations", p.max_outer_iterations, {"count", S::Reference, at_least(1), "outer iterations of Phase I: a new pick plan and object path each"});
  v.field("resume_at_finest_level", p.resume_at_finest_level, {"bool", S::Project, any_value(), "later outer iterations start at the finest level once one got there"});
  v.field("max_stalled_iterations", p.max_stalled_iterations, {"count", S::Project, at_least(0), "stop Phase I after this many iterations without progress (0: off)"});
  v.field("stall_diameters", p.stall_diameters, {"agent diameters", S::Project, nonneg, "'without progress': the goal object within this of where it was"});
  v.field("hand_over_again_diameters", p.hand_over_again_diameters, {"agent diameters", S::Project, nonneg, "stuck carries are handed to Phase II again once the object moved this far"});
  v.field("pick_plan_trials", p.pick_plan_trials, {"count", S::Reference, at_least(1), "grasps tried for the pick plan (trial limit, K = 3-4)"});
  v.field("stuck_blocker_side", p.stuck_blocker_side, {"m", S::Paper, nonneg, "side of the blocker put where the object got stuck, so the next path goes round"});
  v.field("regrasp_min_distance", p.regrasp_min_distance, {"m", S::Project, nonneg, "regrasps closer than this to the agent are the grasp just tried"});
  v.field("long_step_regrasps", p.long_step_regrasps, {"count", S::Project, any_value(), "regrasps of a subgoal more than one waypoint ahead (negative: all)"});
  v.field("room_step_diameters", p.room_step_diameters, {"agent diameters", S::Project, pos, "making room: the object is carried on in steps of this ..."});
  v.field("room_max_diameters", p.room_max_diameters, {"agent diameters", S::Project, nonneg, "... up to this far"});
  v.field("trap_lookahead", p.trap_lookahead, {"m", S::Project, nonneg, "direction of the next carry for the way-back check, this far along the path"});
  v.field("trap_clearance", p.trap_clearance, {"m", S::Project, nonneg, "clearance the agent's way back keeps in that check"});
  v.field("trap_tries", p.trap_tries, {"count", S::Project, at_least(1), "Bi-RRT tries of that check"});
  v.field("reachability_cell", p.reachability_cell, {"m", S::Project, pos, "cell of the reachability grid screening transits before a Bi-RRT"});
  v.field("corner_min_offset", p.corner_min_offset, {"m", S::Project, nonneg, "a step-1 subgoal this far off along both axes is tried around a corner"});
  v.field("max_restarts", p.max_restarts, {"count", S::Project, at_least(0), "restarts from the initial state after a failure before the deadline (0: the paper's one attempt)"});
  v.field("merge_pick_and_places", p.merge_pick_and_places, {"bool", S::Project, any_value(), "merge runs of pick-and-places of one body where one carry does"});
  group_field(v, "pick_path", "the Bi-RRT of pick paths (paper ref. [26])", p.pick_path);
  group_field(v, "komo", "the k-order trajectory optimization (paper eq. 1)", p.komo);
  group_field(v, "phase2", "Phase II, the guided forward search for obstacle removal (paper IV-B)", p.phase2);
  group_field(v, "regrasp_route", "the regrasp-aware object route over (object place, agent side) where Phase I got stuck", p.regrasp_route);
  group_field(v, "multi_object", "several goal objects, placed one at a time in a searched order (MO-SeGMan's scheme)", p.multi_object);
}

void visit_parameters(MultiObjectParameters& p, ParameterVisitor& v) {
  using S = ParameterSource;
  v.field("lattice_cell", p.lattice_cell, {"m", S::Project, greater_than(0.0), "lattice spacing of the relaxed routes and the agent's travel that the placement order is estimated from"});
  v.field("route_check_step", p.route_check_step, {"m", S::Project, greater_than(0.0), "a relaxed route is tested against the other objects and goals at most this far apart"});
  v.field("placements_per_object", p.placements_per_object, {"count", S::Project, at_least(1), "placements tried per goal object (re-placements included) before the planner gives up"});
  v.field("backtrack", p.backtrack, {"bool", S::Project, any_value(), "search over placement orders: a failed object is tried after the others, a placement after which all others fail is undone (false: the first failure ends the run)"});
  v.field("placement_time_share", p.placement_time_share, {"1", S::Project, ParameterRange{0.0, 1.0, true, false}, "share of the time left a placement gets while the order search has alternatives (1: all of it)"});
}

void visit_parameters(RegraspRouteParameters& p, ParameterVisitor& v) {
  using S = ParameterSource;
  v.field("enabled", p.enabled, {"bool", S::Project, any_value(), "search a regrasp-aware route where Phase I got stuck at the finest level"});
  v.field("phase2_termination", p.phase2_termination, {"bool", S::Project, any_value(), "Phase II's termination also asks for a regrasp-aware route, the obstacles a node did not move left out"});
  v.field("lattice_step", p.lattice_step, {"m", S::Project, greater_than(0.0), "pitch of the object places, and cell of the agent's reachability around the object: at most the agent's slack in the narrowest passage"});
  v.field("regrasp_cost", p.regrasp_cost, {"m", S::Project, at_least(0.0), "carry length one regrasp is worth in the route's cost"});
  v.field("max_expansions", p.max_expansions, {"count", S::Project, at_least(1), "(place, side) states expanded before the route search gives up"});
  v.field("existence_heuristic_weight", p.existence_heuristic_weight, {"1", S::Project, at_least(1.0), "heuristic weight of Phase II's route tests, which ask only whether a route exists (weighted A*: a route within this factor of the cheapest, found with far fewer expansions)"});
  v.field("relocation_routes", p.relocation_routes, {"count", S::Project, at_least(0), "Phase II children per relocated obstacle carried along a route to a place that leaves the goal object a route"});
  v.field("relocation_max_cost", p.relocation_max_cost, {"m", S::Project, greater_than(0.0), "... places at most this far along the obstacle's route"});
  v.field("relocation_tests", p.relocation_tests, {"count", S::Project, at_least(1), "... goal-object route searches per child at most"});
  v.field("relocation_test_spacing", p.relocation_test_spacing, {"m", S::Project, at_least(0.0), "... places tested at least this far apart"});
}

void visit_parameters(HmapParameters& p, ParameterVisitor& v) {
  using S = ParameterSource;
  group_field(v, "phase1", "Phase I and the primitives (SeGMan's, subgoal_policy every_waypoint, denser spacing)", p.phase1);
  v.field("max_relocation_rounds", p.max_relocation_rounds, {"count", S::Project, at_least(0), "rounds of relocation followed by Phase I before the run fails"});
  v.field("ring_step", p.ring_step, {"m", S::Project, greater_than(0.0), "candidate positions of a relocated obstacle: rings this far apart ..."});
  v.field("rings", p.rings, {"count", S::Project, at_least(1), "... this many rings ..."});
  v.field("ring_directions", p.ring_directions, {"count", S::Project, at_least(1), "... this many points each"});
  v.field("relocation_candidates", p.relocation_candidates, {"count", S::Project, at_least(1), "candidates tried per obstacle, nearest first"});
  v.field("path_check_step", p.path_check_step, {"m", S::Project, greater_than(0.0), "spacing of the blocked path's points checked against obstacles"});
}

void visit_parameters(LevitParameters& p, ParameterVisitor& v) {
  using S = ParameterSource;
  const ParameterRange nonneg = at_least(0.0), pos = greater_than(0.0);
  group_field(v, "primitives", "pick plans, Bi-RRT, pick-and-place (SeGMan's values)", p.primitives);
  v.field("subgoals_per_object", p.subgoals_per_object, {"count", S::Project, at_least(1), "subgoals per reachable object and expansion"});
  v.field("subgoal_radius", p.subgoal_radius, {"m", S::Project, pos, "random subgoals are drawn within this radius of the object"});
  v.field("max_expansions", p.max_expansions, {"count", S::Project, at_least(1), "nodes expanded before the search gives up"});
  v.field("expansions_per_node", p.expansions_per_node, {"count", S::Project, at_least(1), "times a node may be expanded"});
  v.field("reexpansion_weight", p.reexpansion_weight, {"m", S::Project, nonneg, "added to f per earlier expansion of the node"});
  v.field("depth_weight", p.depth_weight, {"m", S::Project, nonneg, "metres of h one solved subproblem is worth"});
  v.field("distance_cell", p.distance_cell, {"m", S::Project, pos, "cell of the goal distance field"});
  v.field("duplicate_distance", p.duplicate_distance, {"m", S::Project, nonneg, "configurations with all bodies this close are one node"});
  v.field("carry_step", p.carry_step, {"m", S::Project, pos, "one pick-and-place step per this much of the carry ..."});
  v.field("min_slices", p.min_slices, {"count", S::Project, at_least(2), "... at least this many ..."});
  v.field("max_slices", p.max_slices, {"count", S::Project, at_least(2), "... at most this many"});
  group_field(v, "bottlenecks", "the bottleneck detector of the bottleneck variant", p.bottlenecks);
  v.field("bottleneck_side_offset", p.bottleneck_side_offset, {"agent diameters", S::Project, nonneg, "subgoals on both sides of a passage, this far beyond its centre"});
  v.field("bottleneck_share", p.bottleneck_share, {"1", S::Project, between(0.0, 1.0), "share of the subgoals taken from the bottlenecks, the rest random"});
}

void visit_parameters(PlanShorteningParameters& p, ParameterVisitor& v) {
  using S = ParameterSource;
  v.field("enabled", p.enabled, {"bool", S::Project, any_value(), "shorten solved plans (every motion-planning benchmark simplifies its paths)"});
  group_field(v, "search", "the shortest-path search of each candidate path", p.search);
  v.field("min_gain_m", p.min_gain_m, {"m", S::Project, at_least(0.0), "a candidate must be this much shorter to be validated and kept"});
  v.field("taut_step_m", p.taut_step_m, {"m", S::Project, greater_than(0.0), "where no path is found, the planner's path is pulled taut from points this far apart"});
  v.field("taut_rounds", p.taut_rounds, {"count", S::Project, at_least(0), "rounds of moving the taut path's bends towards their neighbours' chord"});
  v.field("taut_passes", p.taut_passes, {"count", S::Project, at_least(1), "passes of shortcut and bend moves of the taut path"});
  v.field("clearance_m", p.clearance_m, {"m", S::Project, at_least(0.0), "a shortened path keeps this from walls and bodies it does not hold, or the planner's own clearance where smaller (docs/clearance.md)"});
}

}  // namespace segman
