#include "planner/phase2/blocked_path.hpp"

#include "planner/phase2/grasp_neighbourhood.hpp"

namespace segman {

const char* to_string(BlockedPath path) {
  switch (path) {
    case BlockedPath::AgentToGoalObject: return "type 0: the agent cannot reach the goal object";
    case BlockedPath::AgentToCarrySide:
      return "type 0: the agent cannot reach the side of the goal object the next carry needs";
    case BlockedPath::GoalObjectToGoal: break;
  }
  return "type 1: the goal object has no path to the goal";
}

int blockage_type(BlockedPath path) { return path == BlockedPath::GoalObjectToGoal ? 1 : 0; }

PickPlan find_pick_plan_if_approachable(const World& world, const Vec2& agent, int body,
                                        const SegmanParameters& params, std::mt19937_64& rng,
                                        const Deadline& deadline) {
  if (deadline.expired()) return PickPlan{false, {}, 0, "deadline expired"};
  RrtParameters rrt = params.pick_path;
  rrt.seed = rng();
  rrt.stop = deadline.stop_condition();
  const PathResult approach = plan_path_to_grasp_neighbourhood(world, agent, body, 0, rrt);
  if (!approach.found)
    return PickPlan{false, {}, 0, "no agent path to the object: " + approach.failure};
  // The grasp trials start from the sides the agent can reach: a box just behind a doorway has
  // one such side, which random touch points rarely draw.
  const ReachabilityGrid grid(world, 0, params.reachability_cell);
  return find_pick_plan(world, agent, body, 0, params, rng, deadline, &grid);
}

SegmanParameters reachability_parameters(const SegmanParameters& params) {
  SegmanParameters reach = params;
  reach.pick_plan_trials = params.phase2.reach_grasp_trials;
  reach.pick_path.tries = params.phase2.reach_rrt_tries;
  return reach;
}

BlockedPathQuery::BlockedPathQuery(const World& world, const Blockage& blockage,
                                   const SegmanParameters& params)
    : world_(world),
      path_(blockage.path),
      avoid_(blockage.avoid),
      sides_(blockage.sides),
      params_(params),
      reach_params_(reachability_parameters(params)),
      goal_object_(world.scene().goal_object_index()) {
  initially_crowding_ = bodies_crowding_stuck_places();
}

BodyMask BlockedPathQuery::bodies_crowding_stuck_places() const {
  BodyMask crowding = 0;
  const double room = params_.phase2.stuck_room_diameters * 2.0 * world_.scene().agent.radius;
  const std::vector<int> obstacles = world_.scene().movable_obstacle_indices();
  for (const RoundedBox& place : avoid_)
    for (const int body : obstacles)
      if (world_.disc_body_distance(place.center, 0.5 * place.size.minCoeff(), body).distance <
          room)
        crowding |= body_bit(body);
  return crowding;
}

PathResult BlockedPathQuery::path_with_removed(const Vec2& agent, const ObjectSet& removed,
                                               std::mt19937_64& rng,
                                               const Deadline& deadline) const {
  const BodyMask passable = body_mask(removed);
  if (path_ == BlockedPath::AgentToCarrySide)
    return path_to_a_side(agent, passable, params_.phase2.elimination_rrt_tries, rng, deadline);
  if (path_ == BlockedPath::AgentToGoalObject) {
    RrtParameters rrt = params_.pick_path;
    rrt.tries = params_.phase2.elimination_rrt_tries;
    rrt.seed = rng();
    rrt.stop = deadline.stop_condition();
    return plan_path_to_grasp_neighbourhood(world_, agent, goal_object_, passable, rrt);
  }
  const int tries = params_.phase2.elimination_rrt_tries;
  PathResult path = object_path(passable, /*avoiding_stuck_places=*/true, tries, rng, deadline);
  if (path.found || initially_crowding_ == 0 || (initially_crowding_ & ~passable) != 0)
    return path;
  // Every obstacle crowding a stuck place removed: the route through it may be followed now.
  return object_path(passable, /*avoiding_stuck_places=*/false, tries, rng, deadline);
}

PathResult BlockedPathQuery::object_path(BodyMask passable, bool avoiding_stuck_places,
                                         int tries, std::mt19937_64& rng,
                                         const Deadline& deadline) const {
  ObjectSpaceOptions space;
  space.passable = passable;
  if (avoiding_stuck_places) space.blockers = avoid_;
  RrtParameters rrt = RrtParameters::object_path(0);
  rrt.tries = tries;
  rrt.seed = rng();
  rrt.stop = deadline.stop_condition();
  return plan_object_path(world_, goal_object_, world_.scene().goal.center, space, rrt);
}

PathResult BlockedPathQuery::path_to_a_side(const Vec2& agent, BodyMask passable, int tries,
                                           std::mt19937_64& rng,
                                           const Deadline& deadline) const {
  PathResult result;
  result.failure = "no carry side given";
  for (const Vec2& side : sides_) {
    RrtParameters rrt = params_.pick_path;
    rrt.tries = tries;
    rrt.seed = rng();
    rrt.stop = deadline.stop_condition();
    result = plan_agent_path(world_, agent, side, passable, rrt);
    if (result.found) break;
  }
  return result;
}

PathClearance BlockedPathQuery::clearance(const Vec2& agent, std::mt19937_64& rng,
                                          const Deadline& deadline) const {
  const auto clear_if = [](bool found) {
    return found ? PathClearance::Clear : PathClearance::Blocked;
  };
  if (deadline.expired()) return PathClearance::Blocked;
  if (path_ == BlockedPath::AgentToCarrySide)
    return clear_if(
        path_to_a_side(agent, 0, params_.phase2.termination_rrt_tries, rng, deadline).found);
  if (path_ == BlockedPath::AgentToGoalObject) {
    return clear_if(find_pick_plan_if_approachable(world_, agent, goal_object_, reach_params_,
                                                   rng, deadline)
                        .found);
  }
  const int tries = params_.phase2.termination_rrt_tries;
  if (object_path(0, /*avoiding_stuck_places=*/true, tries, rng, deadline).found)
    return PathClearance::Clear;
  if (initially_crowding_ == 0 || bodies_crowding_stuck_places() != 0)
    return PathClearance::Blocked;
  return object_path(0, /*avoiding_stuck_places=*/false, tries, rng, deadline).found
             ? PathClearance::RoomAtStuckPlaces
             : PathClearance::Blocked;
}

}  // namespace segman
