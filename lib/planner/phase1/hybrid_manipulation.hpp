// SeGMan Phase I: hybrid manipulation with adaptive subgoal selection (paper IV-A, SPEC.md
// section 4). From a state, bring the goal object to the goal:
//   1. pick plan for the goal object (pick problem + Bi-RRT);                  [IV-A.1]
//   2. object path X_aux by Bi-RRT in the object-as-agent space;               [IV-A.2]
//   3. follow it with Algorithm 1, one pick-and-place per selected subgoal;    [Alg. 1]
//   4. if it cannot be followed: resample finer (granularity levels), then force another route
//      (a blocker where the object got stuck), then go back to 1 (outer iteration limit).
// The two ways it can be blocked are returned to the caller, which hands them to Phase II
// (obstacle removal): type 0, the agent cannot reach the goal object; type 1, the goal object
// has no path to the goal.
#pragma once

#include "planner/manipulation_state.hpp"
#include "planner/planner.hpp"
#include "planner/segman_parameters.hpp"
#include "world/world.hpp"

#include <random>
#include <string>

namespace segman {

struct PhaseOneOutcome {
  enum class Kind {
    Reached,                     ///< the goal object is at the goal
    AgentCannotReachGoalObject,  ///< blocked, type 0: no pick plan for the goal object
    NoObjectPath,                ///< blocked, type 1: no object path to the goal
    Failed,                      ///< outer iteration limit
    Timeout,                     ///< the deadline expired
  };
  Kind kind = Kind::Failed;
  std::string reason;
};

class HybridManipulation {
 public:
  /// `world` must stay in the configuration of the state passed to run().
  HybridManipulation(const Scene& scene, World& world, const SegmanParameters& params,
                     std::mt19937_64& rng, const Deadline& deadline);

  /// Extends `state` until the goal object is at the goal, or says why it cannot.
  PhaseOneOutcome run(ManipulationState& state);

 private:
  enum class Following { Reached, Stuck, NoPath, Timeout };
  /// Steps 2-3 on one granularity level: an object path, then Algorithm 1 along it.
  Following follow_object_path(ManipulationState& state, int level,
                               std::vector<RoundedBox>& blockers);
  /// One pick-and-place of the goal object to `subgoal`, its carry seeded with `carry_guess`.
  bool place_goal_object(ManipulationState& state, const Vec2& subgoal,
                         const std::vector<Vec2>& carry_guess, int level);
  /// solve_pick_and_place, then commit_pick_and_place (the validator) when feasible.
  bool solve_and_commit(ManipulationState& state, const PickAndPlaceProblem& problem);

  const Scene& scene_;
  World& world_;
  const SegmanParameters& params_;
  std::mt19937_64& rng_;
  const Deadline& deadline_;
  int goal_object_;
  Vec2 stuck_at_ = Vec2::Zero();  ///< the subgoal the last failed following could not reach
};

}  // namespace segman
