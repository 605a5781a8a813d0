// SeGMan Phase I: hybrid manipulation with adaptive subgoal selection (paper IV-A, docs/design.md
// "Phase I"). From a state, bring the goal object to the goal:
//   1. pick plan for the goal object (pick problem + Bi-RRT);                  [IV-A.1]
//   2. object path X_aux by Bi-RRT in the object-as-agent space;               [IV-A.2]
//   3. follow it with Algorithm 1, one pick-and-place per selected subgoal;    [Alg. 1]
//   4. if it cannot be followed: resample finer (granularity levels), then force another route
//      (a blocker where the object got stuck), then go back to 1 (outer iteration limit),
//      resuming at the finest level (SegmanParameters::resume_at_finest_level).
// The two ways it can be blocked are returned to the caller, which hands them to Phase II
// (obstacle removal): type 0, the agent cannot reach the goal object; type 1, the goal object
// has no path to the goal, or (when the scene has movable obstacles) none but through a place
// where the object got stuck (step 4: "a new pick, possibly with obstacles removed").
// The k-order program cannot follow an object path round a turn of a one-cell corridor when the
// agent has no way to the object's far side; a route that needs obstacles moved is then the
// only one, and Phase I alone would spend its outer iterations on the route it cannot follow.
#pragma once

#include "motion/reachability_grid.hpp"

#include "planner/manipulation_state.hpp"
#include "planner/phase1/adaptive_subgoal_selection.hpp"
#include "planner/planner.hpp"
#include "planner/segman_parameters.hpp"
#include "world/world.hpp"

#include <optional>
#include <random>
#include <string>

namespace segman {

struct PhaseOneOutcome {
  enum class Kind {
    Reached,                     ///< the goal object is at the goal
    AgentCannotReachGoalObject,  ///< blocked, type 0: no pick plan for the goal object
    AgentCannotReachCarrySide,   ///< blocked, type 0: stuck, the carry's push/pull side unreachable
    NoObjectPath,                ///< blocked, type 1: no object path to the goal
    Failed,                      ///< outer iteration limit
    Timeout,                     ///< the deadline expired
  };
  Kind kind = Kind::Failed;
  std::string reason;
  /// NoObjectPath only: where the goal object got stuck on every route Phase I found; a route
  /// that opens must avoid them (Blockage::avoid).
  std::vector<RoundedBox> avoid = {};
  /// AgentCannotReachCarrySide only: the agent positions from which the stuck carry can be made.
  std::vector<Vec2> sides = {};
  /// The blockage is one Phase I handed over while it still had outer iterations to try (a
  /// stuck carry): if it cannot be cleared, Phase I may go on alone
  /// (HybridManipulation::keep_stuck_carries).
  bool phase_one_could_go_on = false;
};

/// Subgoals of the goal object over the runs of one HybridManipulation. A corner carry
/// (place_around_corner) inserts its corner as one more subgoal, tried and reached, so that
/// `reached` is exactly the number of the goal object's pick-and-places in the plan.
struct SubgoalCounts {
  int tried = 0;    ///< waypoints asked for (Algorithm 1 line 3), plus inserted corners
  int reached = 0;  ///< of them feasible and committed (line 8)
  int object_paths = 0;  ///< object paths planned: one per granularity level run (step 2)
};

class HybridManipulation {
 public:
  /// `world` must stay in the configuration of the state passed to run(). `policy` chooses the
  /// subgoals along each object path: SeGMan's Algorithm 1, or every waypoint in order (the
  /// H-MaP baseline).
  HybridManipulation(const Scene& scene, World& world, const SegmanParameters& params,
                     std::mt19937_64& rng, const Deadline& deadline,
                     SubgoalPolicy policy = SubgoalPolicy::Adaptive);

  /// Extends `state` until the goal object is at the goal, or says why it cannot.
  PhaseOneOutcome run(ManipulationState& state);

  /// A stuck carry is not handed over as a blockage again until the goal object has left the
  /// place it is at now (SegmanParameters::hand_over_again_diameters): Phase I keeps to its own
  /// outer iterations (new pick plans, stuck-place blockers), as when the scene has no movable
  /// obstacles. For a blockage the obstacle removal could not clear: asking again from the same
  /// place would repeat the same search, but a stuck carry elsewhere is another blockage.
  /// `for_good`: never hand one over again (no obstacle removal round is left).
  void keep_stuck_carries(bool for_good = false);
  /// The next run's first object path need not avoid the stuck places of the last blockage
  /// handed over: the obstacle removal made room there (ObstacleRemovalOutcome::
  /// room_at_stuck_places) instead of opening a route around them.
  void forget_stuck_places() { avoid_.clear(); }

  /// Subgoals tried and reached so far, over every run().
  const SubgoalCounts& subgoal_counts() const { return counts_; }

 private:
  enum class Following { Reached, Stuck, NoPath, Timeout };
  /// Steps 2-3 on one granularity level: an object path, then Algorithm 1 along it.
  Following follow_object_path(ManipulationState& state, int level,
                               std::vector<RoundedBox>& blockers);
  /// One pick-and-place of the goal object to `subgoal`, its carry seeded with `carry_guess`.
  /// `onward`: where the object path goes on from the subgoal (zero at the goal). Regrasps
  /// through the free space (place_with_regrasps); a placement that fails can_carry_on is undone.
  bool place_goal_object(ManipulationState& state, const Vec2& subgoal,
                         const std::vector<Vec2>& carry_guess, int level, const Vec2& onward,
                         int max_regrasps = -1);
  /// Where the object path got stuck at the finest level: the regrasp-aware route
  /// (regrasp_route.hpp) from where the object is, followed leg by leg with Algorithm 1 at the
  /// finest level, each carry started from the leg's grasp. All or nothing: `state` is extended
  /// only when the goal object reached the goal. Not searched again while the object stays
  /// where the last search found no route or its route could not be followed.
  bool follow_regrasp_route(ManipulationState& state);
  /// The agent's free-space components in the World's current configuration (cached while no
  /// body moves): regrasp transits and the way back are not searched for across them.
  const ReachabilityGrid& reachability() { return reachability_.grid(world_); }
  /// That grid as a screen of transits (place_with_regrasps, follow_regrasp_route).
  TransitScreen reachability_screen() {
    return [this](const Vec2& a, const Vec2& b) { return reachability().may_connect(a, b); };
  }
  /// Steps per phase of a pick-and-place: SegmanParameters::slices[level] at most, but no more
  /// than the longer of the reach and the carry needs at slice_step per step (min_slices at
  /// least). A few-centimetre step at the finest level then costs a small program, not a
  /// 200-variable one whose dense SQP dominates the run time.
  int slices_for(int level, const Vec2& agent, double carry_length) const;
  /// A diagonal step the object cannot make in one carry (the path cuts the corner of a corridor
  /// turn, where no grasp can push both ways at once) made as two carries along the object's
  /// axes (body_frame_bounds; the world's for an unturned object) through either corner of the L
  /// between the object and the subgoal: two pick-and-places. Nothing rotates, and a corridor
  /// the object fits runs along its faces, so a turn of a corridor is such a corner.
  bool place_around_corner(ManipulationState& state, const Vec2& subgoal, int level,
                           const Vec2& onward);
  /// Whether, in `state` (the World in its configuration), the agent can still get back to where
  /// it stood when this Phase I run started, or to its initial position, or else behind the
  /// object to push it `onward` (Bi-RRT queries). A carry that pulls the object into a corridor
  /// leaves the agent shut in beyond it (Maze Easy: in the crossing, the object behind it in the
  /// only way back), and no later pick-and-place can undo that. Always true when `onward` is zero
  /// (the goal is reached) or both home points are covered.
  bool can_carry_on(const ManipulationState& state, const Vec2& onward);
  /// Of the two sides of the goal object from which its stuck carry (towards stuck_towards_) is
  /// made, a push from behind or a pull from ahead along the carry's main axis, those that only
  /// movable obstacles keep the agent from: free of walls for the agent disc, not reachable in
  /// the World's configuration, reachable with the movable obstacles removed (reachability
  /// grids). Empty when the scene has none or the agent can reach a side already.
  std::vector<Vec2> sides_only_obstacles_keep_from(const ManipulationState& state);
  /// A stuck carry that must turn the goal object off the axis it came along (stuck_incoming_,
  /// else the way the agent pushes it), while the agent can reach neither side across that axis:
  /// carries the object on along the axis in steps (SegmanParameters::room_step_diameters) until
  /// the agent can, so that the next pick plan and object path turn it from there (the object
  /// plugged the mouth of a one-cell corridor). Returns whether `state` was extended so.
  bool make_room(ManipulationState& state);
  /// Whether the agent can get (Bi-RRT, as for the way back) to the middle of a side of the goal
  /// object across `axis`, from which a carry turns the object off that axis.
  bool can_reach_turn_side(const Vec2& agent, int axis);
  /// Whether an agent transit from `agent` to `point` exists in the World's configuration: the
  /// reachability grid first, then a Bi-RRT that keeps SegmanParameters::trap_clearance.
  bool agent_can_get_to(const Vec2& agent, const Vec2& point);
  /// The grasps from which the goal object, where it is now, is pushed along `onward`'s main axis
  /// in the object's frame: free candidates beyond the side facing away.
  std::vector<Vec2> push_grasps(const Vec2& agent, const Vec2& onward) const;

  std::optional<Vec2> route_failed_at_;  ///< the object's place when follow_regrasp_route failed

  const Scene& scene_;
  World& world_;
  const SegmanParameters& params_;
  std::mt19937_64& rng_;
  const Deadline& deadline_;
  SubgoalPolicy policy_;
  SubgoalCounts counts_;
  int goal_object_;
  Vec2 stuck_at_ = Vec2::Zero();     ///< the subgoal the last failed following could not reach
  bool stuck_blocker_fits_ = false;  ///< a blocker at stuck_at_ leaves the object and goal free
  Vec2 stuck_towards_ = Vec2::Zero();  ///< the next subgoal the stuck object could not reach
  /// Direction the stuck object came along its last object path (zero: it did not move a whole
  /// arc of it).
  Vec2 stuck_incoming_ = Vec2::Zero();
  Vec2 home_ = Vec2::Zero();         ///< the agent's position when run() started
  /// The stuck places of the last blockage handed over: the next run's first object path avoids
  /// them, since the obstacle removal opened a route that does (unless it made room there
  /// instead: forget_stuck_places).
  std::vector<RoundedBox> avoid_;
  /// Where the goal object was when stuck carries were last kept (keep_stuck_carries); empty
  /// while they are handed over as blockages.
  std::optional<Vec2> stuck_carries_kept_at_;
  bool stuck_carries_kept_for_good_ = false;
  /// The agent's free-space components (reachability()), keyed by every body's position: Phase
  /// I moves only the goal object, but this object lives across blockage rounds, and Phase II
  /// moves obstacles between them.
  CachedReachability reachability_;
};

}  // namespace segman
