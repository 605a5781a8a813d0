// Every constant of the SeGMan planner (paper IV-A, IV-B; docs/design.md) in one place.
// The primitives keep their own parameter structs (RrtParameters, KomoParameters,
// Phase2Parameters); this struct holds them plus the constants of the planner's own loops.
#pragma once

#include "motion/rrt_parameters.hpp"
#include "optimization/komo_parameters.hpp"
#include "planner/phase1/adaptive_subgoal_selection.hpp"
#include "planner/multi_object/multi_object_parameters.hpp"
#include "planner/regrasp_route.hpp"
#include "planner/phase2/phase2_parameters.hpp"

#include <array>

namespace segman {

class ParameterVisitor;

struct SegmanParameters {
  // ---- Phase I: hybrid manipulation with adaptive subgoal selection (paper IV-A). ----
  /// theta of Algorithm 1: consecutive feasible subgoals before the step doubles (*ref* 3).
  int step_increment_threshold = 3;
  /// Granularity levels of the object path (*ref* L = 3). Level l resamples the object path with
  /// subgoal_spacing[l] between subgoals and solves each pick-and-place with slices[l] steps per
  /// phase; a finer path makes each pick-and-place shorter, so easier, at the cost of more PnPs.
  static constexpr int kGranularityLevels = 3;
  /// Arc length between consecutive subgoals of the resampled object path on each level, metres
  /// (project; the reference resamples the raw RRT path): 0.25 m at level 0 (over half an agent
  /// diameter, so open stretches take few PnPs; Algorithm 1 tries the goal first anyway), then
  /// 0.1 m and 0.04 m, the finest about one RRT step.
  std::array<double, kGranularityLevels> subgoal_spacing = {0.25, 0.1, 0.04};
  /// How the subgoals along an object path are chosen: Algorithm 1 (paper IV-A), or, for the
  /// ablation study, every waypoint of the resampled path in order (a fixed granularity).
  SubgoalPolicy subgoal_policy = SubgoalPolicy::Adaptive;
  /// Steps per phase of the pick-and-place problem on each level (*ref* 20, 30, 50).
  std::array<int, kGranularityLevels> slices = {20, 30, 50};
  /// ... but a short pick-and-place gets fewer (HybridManipulation::slices_for): one step per
  /// slice_step metres of the longer of its reach and carry, at least min_slices. This
  /// implementation's choice, made with SLSQP (whose dense QP grows with the cube of the
  /// variables); the dense check adds checkpoints where a coarse step cuts a corner. 3 cm: the long steps Algorithm 1 tries first at the finest level are the expensive
  /// failures, and fewer slices halve them at the same solve rate (measured: docs/CHANGELOG.md).
  double slice_step = 0.03;
  int min_slices = 10;
  /// Outer iterations of Phase I: a new pick plan and object path each (*ref* 20).
  int max_outer_iterations = 20;
  /// Once an outer iteration of a Phase I run has got down to the finest granularity level, the
  /// later ones (a new pick plan, new object paths) start there: the coarser levels failed from
  /// where the object is now, or a few centimetres back along the same path. This
  /// implementation's choice; the reference starts every iteration at level 0. It speeds up
  /// Maze Hard, the one task that runs several outer iterations (measured: docs/CHANGELOG.md).
  bool resume_at_finest_level = true;
  /// If positive, a Phase I run stops (fails, and SeGMan starts again: max_restarts) once this
  /// many outer iterations in a row have ended with the goal object within stall_diameters agent
  /// diameters of where the first of them left it. Off (0): the restart it brings on early
  /// repeats the Phase II rounds before it, and over the generated suite it cost as many scenes
  /// as it saved (docs/design.md, Phase I parameters).
  int max_stalled_iterations = 0;
  double stall_diameters = 0.25;
  /// After the obstacle removal failed to clear a stuck carry Phase I handed over, Phase I goes
  /// on alone; once an outer iteration starts with the goal object more than this many agent
  /// diameters from where it was then, stuck carries are handed over again: a blockage there is
  /// not the one the removal failed on. This project's choice: two diameters are about two cells
  /// of a generated grid, beyond the few centimetres a failed carry moves the object.
  double hand_over_again_diameters = 2.0;
  /// Grasps tried for the pick plan, each connected to the agent by Bi-RRT (paper IV-A.1 "trial
  /// limit"; *ref* K = 3-4 grasp tries).
  int pick_plan_trials = 4;
  /// Side of the square blocker put where the goal object got stuck at the last granularity
  /// level, so that the next object path takes another route (paper IV-A, granularity), metres.
  double stuck_blocker_side = 0.2;
  /// A failed pick-and-place is retried from every free grasp side of the goal object reached by
  /// a Bi-RRT transit; grasps closer than this to the agent are the one just tried, metres.
  double regrasp_min_distance = 0.05;
  /// ... but a subgoal more than one waypoint ahead gets at most this many regrasps: Algorithm 1
  /// halves the step when it fails, and a long carry that no grasp can make costs a Bi-RRT and a
  /// solver run per grasp side (negative: every grasp, as at step 1).
  int long_step_regrasps = 1;
  /// Making room (HybridManipulation::make_room): when the goal object got stuck at the finest
  /// level because the agent cannot reach the side of it the next carry needs (the object plugs
  /// the mouth of a one-cell corridor, the agent behind it), the object is carried on in the
  /// direction it came, in steps of room_step_diameters agent diameters up to
  /// room_max_diameters, until the agent can reach a side it could not. This project's choice:
  /// the agent must pass the object's place, so a little more than one agent diameter beyond it.
  double room_step_diameters = 0.4;
  double room_max_diameters = 1.6;
  /// How far along the object path past a subgoal the direction of the next carry is taken, for
  /// the check that a pick-and-place does not shut the agent in (HybridManipulation::
  /// can_carry_on), metres: about one object length.
  double trap_lookahead = 0.3;
  /// Clearance the agent's way back must keep in that check, metres (the Bi-RRT's interior
  /// states grown by it, see RrtParameters::motion_resolution).
  double trap_clearance = 0.01;
  /// Bi-RRT tries of that check (RrtParameters::tries). One: a way back that one try of the
  /// sample cap does not find is rarely found by a restart (8 of 932 successful checks over the
  /// 15 tasks x seeds 1-10 needed a second try), while each refused placement paid all three.
  int trap_tries = 1;
  /// Cell side of the reachability grid that screens regrasp transits and the way back before a
  /// Bi-RRT is paid for, metres (HybridManipulation::reachability; ~40 000 disc checks, ~12 ms).
  double reachability_cell = 0.02;
  /// A step-1 subgoal that cannot be reached directly is tried around a corner (two axis-aligned
  /// carries, HybridManipulation::place_around_corner) when it is off the object's position by at
  /// least this much along both axes, metres.
  double corner_min_offset = 0.01;

  // ---- Restarts (SegmanPlanner::plan). ----
  /// A run that fails before its deadline (Phase I's iteration limit, Phase II's expansion or
  /// round limits) starts again from the initial state, the random generator running on, at
  /// most this many times: the planner is randomized (Bi-RRT samples, random grasps), and a
  /// failure is often one unlucky object path or grasp, while the rest of the time budget would
  /// go unused. This project's choice, not the paper's; 0 gives the paper's single attempt.
  int max_restarts = 8;

  // ---- After planning (planner/pick_and_place_merging.hpp). ----
  /// Whether a solved plan's runs of pick-and-places of one body are merged where one carry along
  /// the same path of the body does. This implementation's addition, not the paper's; false gives
  /// the plan as Phase I and Phase II made it.
  bool merge_pick_and_places = true;

  // ---- The primitives. ----
  RrtParameters pick_path = RrtParameters::pick_path();
  KomoParameters komo;
  Phase2Parameters phase2;
  /// The regrasp-aware object route Phase I falls back on where it got stuck (regrasp_route.hpp).
  RegraspRouteParameters regrasp_route;
  /// Several goal objects, placed one at a time (multi_object/goal_object_sequence.hpp); the
  /// baselines use these too, through their SeGMan primitives.
  MultiObjectParameters multi_object;
};

/// The field table (parameter_table/parameter_table.hpp).
void visit_parameters(SegmanParameters& p, ParameterVisitor& v);

}  // namespace segman
