// The pick-and-place problem (paper eq. 1 and Algorithm 1 line 5): two phases
// of `slices` steps in one k-order trajectory x_0..x_{2S}:
//   phase 1 (t = 1..S):   the agent reaches the object, which stays where it is and is an
//                         obstacle; touch(agent, object) at the grasp step S;
//   mode switch at S:     the object is attached (stable): origin = x_t + offset for t >= S,
//                         offset = object position - x_S;
//   phase 2 (t = S..2S):  the agent carries it; positionDiff(object, subgoal) at t = 2S, hard
//                         (following the goal path) or soft (relocating an obstacle);
//   every step:           no penetration (agent vs walls/bodies, carried object vs walls/bodies);
//                         an agent that starts touching the object may touch it along the reach.
// The verdict is dense: the result is checked at check_step spacing with the World queries.
// Hopeless attempts are refused early, since infeasible problems dominate the run time: one
// whose initial carry lies deep in a wall is not started (KomoParameters::
// max_initial_penetration), one whose solver stops far from feasibility is not run again
// (abandon_violation).
#pragma once

#include "optimization/komo_parameters.hpp"
#include "manipulation_plan/plan.hpp"
#include "world/world.hpp"

#include <functional>
#include <optional>
#include <random>
#include <string>
#include <vector>

namespace segman {

/// A cheap necessary condition for an agent transit from a to b in the World's current
/// configuration (false: none exists, and nothing is searched or solved for it), e.g.
/// ReachabilityGrid::may_connect.
using TransitScreen = std::function<bool(const Vec2& a, const Vec2& b)>;

/// How positionDiff(object, subgoal) enters the problem.
enum class Placement {
  Hard,  ///< equality: the object ends at the subgoal (to placement_tolerance) or it fails
  Soft,  ///< cost |placement_weight (object - subgoal)|^2: it ends as near as the world allows
};

struct PickAndPlaceProblem {
  Vec2 agent_start = Vec2::Zero();  ///< x_0: where the agent is now
  int body = -1;  ///< the object (index into Scene::bodies), where the World has it now
  Vec2 subgoal = Vec2::Zero();      ///< where the object's origin should end
  int slices = KomoParameters::kReferenceSlices;  ///< steps per phase
  Placement placement = Placement::Hard;
  double placement_weight = KomoParameters::kReferencePlacementWeight;  ///< Soft only
  /// Agent position at the grasp to start from; by default the grasp side whose carry along the
  /// object path guess collides least (see grasp_candidates).
  std::optional<Vec2> grasp_guess;
  /// Initial path of the object's origin, e.g. the object-as-agent RRT waypoints from its
  /// position to the subgoal (its first and last points are replaced by those two). Empty: the
  /// straight line.
  std::vector<Vec2> object_path_guess;
  /// Screens the reach of every attempt (optional): an attempt whose grasp it says the agent
  /// cannot get to from agent_start is not run (the reach phase only bends a motion locally; it
  /// cannot cross into another free-space component), and it still counts as one of the
  /// attempts, so the screen saves solver runs and changes no other result (but for the random
  /// restart, when it is on: a refused random attempt draws no noise from the generator).
  TransitScreen reach_screen;
};

struct PickAndPlaceResult {
  bool feasible = false;
  std::string reason;              ///< why not feasible (empty when feasible)
  int body = -1;
  std::vector<Vec2> trajectory;    ///< agent positions x_0..x_{2S}
  int grasp_step = 0;              ///< S: trajectory[S] is the grasp (end of the reach)
  Vec2 offset = Vec2::Zero();      ///< object origin - agent while carried
  Vec2 object_final = Vec2::Zero();  ///< object origin at the end of the carry
  double placement_error = 0.0;    ///< |object_final - subgoal|
  int attempts = 0;                ///< attempts used (1 + retries, + 1 random restart)
  int evaluations = 0;             ///< NLopt evaluations over all attempts
};

/// The grasps the attempts of solve_pick_and_place start from, best first (problem.grasp_guess,
/// then the free candidate grasps: least colliding initial guess, pushes before pulls, shortest
/// reach). A planner that moves the agent to a grasp by other means tries them in this order.
std::vector<Vec2> ranked_grasps(const World& world, const PickAndPlaceProblem& problem,
                                const KomoParameters& params);

/// Solves the problem: the first attempt from problem.grasp_guess (or the best grasp side), then
/// up to params.pick_and_place_retries more from the next best grasp sides. Deterministic.
PickAndPlaceResult solve_pick_and_place(const World& world, const PickAndPlaceProblem& problem,
                                        const KomoParameters& params);

/// As above, then, when params.random_restart, one more attempt from a random initialisation
/// drawn from `rng` (*ref*: the second retry is random): a random grasp and noise on the
/// interior of the path.
PickAndPlaceResult solve_pick_and_place(const World& world, const PickAndPlaceProblem& problem,
                                        std::mt19937_64& rng, const KomoParameters& params);

/// The plan segments of a feasible result: a transit (the reach, x_0..x_S) and a transfer (the
/// carry, x_S..x_{2S}, carrying the body at result.offset). They validate when appended to a plan
/// that leaves the agent at x_0 and the body where the World had it. std::invalid_argument for an
/// infeasible result.
std::vector<Segment> to_plan_segments(const PickAndPlaceResult& result, const Scene& scene);

}  // namespace segman
