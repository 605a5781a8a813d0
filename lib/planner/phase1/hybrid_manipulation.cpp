#include "planner/phase1/hybrid_manipulation.hpp"

#include "motion/bi_rrt.hpp"
#include "manipulation_plan/polyline.hpp"
#include "motion/reachability_grid.hpp"
#include "optimization/clearance.hpp"
#include "optimization/grasp.hpp"
#include "optimization/pick_and_place.hpp"
#include "planner/phase1/adaptive_subgoal_selection.hpp"
#include "planner/phase1/object_path.hpp"
#include "planner/phase1/pick_plan.hpp"
#include "planner/regrasp_route.hpp"
#include "planner/regrasp_placement.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>
#include <utility>

namespace segman {

namespace {
/// The axis (0 or 1) a motion mostly goes along, in the coordinates it is given in: those of the
/// goal object's frame (body_frame_bounds), along whose faces a corridor it is carried in runs.
int main_axis(const Vec2& v) { return std::abs(v.x()) >= std::abs(v.y()) ? 0 : 1; }
}  // namespace

HybridManipulation::HybridManipulation(const Scene& scene, World& world,
                                       const SegmanParameters& params, std::mt19937_64& rng,
                                       const Deadline& deadline, SubgoalPolicy policy)
    : scene_(scene),
      world_(world),
      params_(params),
      rng_(rng),
      deadline_(deadline),
      policy_(policy),
      goal_object_(scene.goal_object_index()),
      reachability_(params.reachability_cell) {}

void HybridManipulation::keep_stuck_carries(bool for_good) {
  stuck_carries_kept_for_good_ = stuck_carries_kept_for_good_ || for_good;
  stuck_carries_kept_at_ = world_.body_position(goal_object_);
  avoid_.clear();
}

PhaseOneOutcome HybridManipulation::run(ManipulationState& state) {
  using Kind = PhaseOneOutcome::Kind;
  home_ = state.configuration.agent;
  const int levels = SegmanParameters::kGranularityLevels;
  bool finest_level_reached = false;  // see SegmanParameters::resume_at_finest_level
  Vec2 stall_anchor = world_.body_position(goal_object_);  // see max_stalled_iterations
  int stalled = 0;
  for (int iteration = 0; iteration < params_.max_outer_iterations; ++iteration) {
    if (deadline_.expired()) return {Kind::Timeout, "deadline expired in Phase I"};
    if (stuck_carries_kept_at_ && !stuck_carries_kept_for_good_ &&
        (world_.body_position(goal_object_) - *stuck_carries_kept_at_).norm() >
            params_.hand_over_again_diameters * 2.0 * scene_.agent.radius) {
      spdlog::debug("phase I: the goal object left the place of the last uncleared blockage; "
                    "stuck carries are handed over again");
      stuck_carries_kept_at_.reset();
    }
    // 1. Pick plan (IV-A.1).
    const PickPlan pick = find_pick_plan(world_, state.configuration.agent, goal_object_, 0,
                                         params_, rng_, deadline_, &reachability());
    if (!pick.found) {
      if (deadline_.expired()) return {Kind::Timeout, "deadline expired in the pick plan"};
      return {Kind::AgentCannotReachGoalObject, "no pick plan for the goal object: " + pick.reason};
    }
    if (const std::string rejected = commit_transit(state, scene_, pick.agent_path);
        !rejected.empty()) {
      spdlog::debug("phase I: pick path rejected by the validator: {}", rejected);
      continue;
    }
    // 2-4. Object path and Algorithm 1, coarse to fine; at the finest level the place where the
    // object got stuck becomes a blocker, once, to force a different route.
    std::vector<RoundedBox> blockers = std::exchange(avoid_, {});
    const int first_attempt =
        finest_level_reached && params_.resume_at_finest_level ? levels - 1 : 0;
    for (int attempt = first_attempt; attempt <= levels; ++attempt) {
      const int level = std::min(attempt, levels - 1);
      if (level == levels - 1) finest_level_reached = true;
      if (attempt == levels) {
        // Stuck just before the goal: no blocker can force another route without closing the
        // goal (or the object's own place) too.
        if (!stuck_blocker_fits_) break;
        blockers.push_back(
            RoundedBox{stuck_at_, Vec2::Constant(params_.stuck_blocker_side), 0.0});
        spdlog::debug("phase I: blocker at ({:.3f}, {:.3f}) for a different object path",
                      stuck_at_.x(), stuck_at_.y());
      } else if (attempt > 0) {
        spdlog::debug("phase I: granularity level {} (subgoal spacing {:.3f} m, {} slices)", level,
                      params_.subgoal_spacing[level], params_.slices[level]);
      }
      switch (follow_object_path(state, level, blockers)) {
        case Following::Reached: return {Kind::Reached, ""};
        case Following::Timeout: return {Kind::Timeout, "deadline expired following the object path"};
        case Following::NoPath:
          if (attempt == first_attempt && blockers.empty())
            return {Kind::NoObjectPath, "no object path from the goal object to the goal"};
          if (!stuck_carries_kept_at_ && !scene_.movable_obstacles.empty()) {
            // The stuck places closed every route: moving obstacles may open another.
            avoid_ = blockers;
            return {Kind::NoObjectPath,
                    "no object path but through where the goal object got stuck", blockers, {},
                    true};
          }
          attempt = levels;  // the blocker closed every route: back to a new pick plan
          break;
        case Following::Stuck:
          // Stuck at the finest level: a route over (place, side) may go where the object path
          // could not be followed (a turn the agent cannot get round to make).
          if (level == levels - 1 && follow_regrasp_route(state)) return {Kind::Reached, ""};
          // If only movable obstacles keep the agent from the side
          // the carry must be made from, that is a blockage for the obstacle removal.
          if (level == levels - 1 && !stuck_carries_kept_at_) {
            std::vector<Vec2> sides = sides_only_obstacles_keep_from(state);
            if (!sides.empty())
              return {Kind::AgentCannotReachCarrySide,
                      "the agent cannot reach the side of the goal object the next carry needs",
                      {}, std::move(sides), true};
          }
          // The object itself may keep the agent from the side: carried on a little, it lets
          // the agent round it, and the next pick plan and object path start from there.
          if (level == levels - 1 && make_room(state)) attempt = levels;
          break;
      }
    }
    spdlog::debug("phase I: iteration {} could not follow the object path; new pick plan",
                  iteration);
    const Vec2 object = world_.body_position(goal_object_);
    if ((object - stall_anchor).norm() <= params_.stall_diameters * 2.0 * scene_.agent.radius) {
      if (params_.max_stalled_iterations > 0 && ++stalled >= params_.max_stalled_iterations)
        return {Kind::Failed, "Phase I stalled: " + std::to_string(stalled) +
                                  " outer iterations in a row left the goal object where it was"};
    } else {
      stall_anchor = object;
      stalled = 0;
    }
  }
  return {Kind::Failed, "Phase I iteration limit (" + std::to_string(params_.max_outer_iterations) +
                            ") reached"};
}

HybridManipulation::Following HybridManipulation::follow_object_path(
    ManipulationState& state, int level, std::vector<RoundedBox>& blockers) {
  ObjectSpaceOptions space;
  space.blockers = blockers;
  RrtParameters rrt = RrtParameters::object_path(level);
  rrt.seed = rng_();
  rrt.stop = deadline_.stop_condition();
  ++counts_.object_paths;
  const PathResult found = plan_object_path(world_, goal_object_, scene_.goal.center, space, rrt);
  if (!found.found) {
    spdlog::debug("phase I: no object path ({})", found.failure);
    return deadline_.expired() ? Following::Timeout : Following::NoPath;
  }
  const ObjectPath path(found.waypoints);
  const std::vector<double> subgoals = path.subgoal_arc_lengths(params_.subgoal_spacing[level]);
  spdlog::debug("phase I: object path of {} waypoints, {:.3f} m, {} subgoals at level {}",
                path.waypoints().size(), path.length(), subgoals.size() - 1, level);

  const auto try_subgoal = [&](int from, int to) {
    // Where the path goes on from this subgoal: the carry must leave the agent a way to it.
    const double ahead = std::min(path.length(), subgoals[to] + params_.trap_lookahead);
    const Vec2 onward = path.at(ahead) - path.at(subgoals[to]);
    const Vec2 subgoal = path.at(subgoals[to]);
    bool feasible =
        place_goal_object(state, subgoal, path.between(subgoals[from], subgoals[to]), level, onward,
                          to - from > 1 ? params_.long_step_regrasps : -1);
    if (!feasible && to - from == 1 && place_around_corner(state, subgoal, level, onward)) {
      feasible = true;
      ++counts_.tried;  // the corner, an inserted subgoal
      ++counts_.reached;
    }
    const Vec2 object = world_.body_position(goal_object_);
    spdlog::debug("phase I: subgoal {} of {} (step {}) {}; object at ({:.3f}, {:.3f}), agent at "
                  "({:.3f}, {:.3f})",
                  to, subgoals.size() - 1, to - from, feasible ? "feasible" : "infeasible",
                  object.x(), object.y(), state.configuration.agent.x(),
                  state.configuration.agent.y());
    return feasible;
  };
  const auto should_stop = [this] { return deadline_.expired(); };
  const int size = static_cast<int>(subgoals.size());
  const SubgoalSelection selection =
      policy_ == SubgoalPolicy::Adaptive
          ? select_subgoals_adaptively(size, params_.step_increment_threshold, try_subgoal,
                                       should_stop)
          : select_every_subgoal(size, try_subgoal, should_stop);
  counts_.tried += static_cast<int>(selection.tried.size());
  counts_.reached += static_cast<int>(selection.reached.size());
  if (selection.reached_goal) return Following::Reached;
  if (selection.stopped) return Following::Timeout;
  // The object stopped at the last reached subgoal. A blocker belongs just ahead of it on the
  // path, but clear of the object's (inflated) footprint, or the next object path could not
  // even start: the first path point far enough from the object.
  const int last = selection.reached.empty() ? 0 : selection.reached.back();
  const Vec2 object = path.at(subgoals[last]);
  const RoundedBox footprint = object_as_agent_footprint(
      scene_, goal_object_, RrtParameters{}.object_min_side_in_agent_diameters);
  // Centre distance at which two axis-aligned squares of these sides cannot overlap whatever the
  // direction: the sum of their half-diagonals.
  const double clearance =
      std::sqrt(0.5) * (params_.stuck_blocker_side + footprint.size.maxCoeff());
  constexpr double kSearchStep = 0.01;  // along the path, metres
  constexpr double kIncomingArc = 0.1;  // of path before the stuck place giving its direction
  double s = subgoals[last];
  while (s < path.length() && (path.at(s) - object).norm() < clearance) s += kSearchStep;
  stuck_at_ = path.at(s);
  stuck_towards_ = path.at(subgoals[std::min<std::size_t>(last + 1, subgoals.size() - 1)]);
  // Only a whole arc gives the direction: the first centimetres of a raw Bi-RRT path wiggle (the
  // tube test: 4 cm of a path into a tube pointed out of it, and the room was made backwards).
  stuck_incoming_ = subgoals[last] >= kIncomingArc
                        ? Vec2(object - path.at(subgoals[last] - kIncomingArc))
                        : Vec2::Zero();
  RoundedBox at_goal = object_as_agent_footprint(scene_, goal_object_, 0.0);
  at_goal.center += scene_.goal.center;
  const RoundedBox blocker{stuck_at_, Vec2::Constant(params_.stuck_blocker_side), 0.0};
  stuck_blocker_fits_ = s < path.length() && rounded_box_distance(blocker, at_goal) > 0.0;
  return Following::Stuck;
}

bool HybridManipulation::place_goal_object(ManipulationState& state, const Vec2& subgoal,
                                           const std::vector<Vec2>& carry_guess, int level,
                                           const Vec2& onward, int max_regrasps) {
  if (deadline_.expired()) return false;
  PickAndPlaceProblem problem;
  problem.agent_start = state.configuration.agent;
  problem.body = goal_object_;
  problem.subgoal = subgoal;
  problem.slices = slices_for(level, state.configuration.agent, path_length(carry_guess));
  problem.placement = Placement::Hard;
  problem.object_path_guess = carry_guess;
  // The grid is asked afresh each time: can_carry_on rebuilds it for the configurations it tries.
  const TransitScreen screen = reachability_screen();
  return place_with_regrasps(world_, scene_, state, problem, params_, rng_, deadline_, screen,
                             [&](const ManipulationState& placed) {
                               if (can_carry_on(placed, onward)) return true;
                               spdlog::debug("phase I: pick-and-place to ({:.3f}, {:.3f}) would "
                                             "shut the agent in: no way back to where it started",
                                             subgoal.x(), subgoal.y());
                               return false;
                             },
                             max_regrasps);
}

bool HybridManipulation::follow_regrasp_route(ManipulationState& state) {
  if (!params_.regrasp_route.enabled || deadline_.expired()) return false;
  const Vec2 object = world_.body_position(goal_object_);
  if (route_failed_at_ && (object - *route_failed_at_).norm() < 1e-9) return false;
  route_failed_at_ = object;  // cleared below if the route takes the object to the goal
  const RegraspRoute route =
      plan_regrasp_route(world_, goal_object_, state.configuration.agent, scene_.goal.center,
                         params_.regrasp_route, [this] { return deadline_.expired(); });
  if (!route.found) {
    spdlog::debug("phase I: no regrasp-aware route ({}; {} states, {} places flooded)",
                  route.failure, route.expansions, route.places_flooded);
    return false;
  }
  spdlog::debug("phase I: regrasp-aware route of {} leg(s) ({} states, {} places flooded)",
                route.legs.size(), route.expansions, route.places_flooded);
  const TransitScreen screen = reachability_screen();
  const RouteFollowing following = segman::follow_regrasp_route(world_, scene_, state, goal_object_, route,
                                                                params_, rng_, deadline_, screen);
  counts_.tried += following.tried;
  counts_.reached += following.reached_subgoals;
  if (!following.reached) return false;
  spdlog::debug("phase I: the regrasp-aware route took the goal object to the goal");
  route_failed_at_.reset();
  return true;
}

int HybridManipulation::slices_for(int level, const Vec2& agent, double carry_length) const {
  return pick_and_place_slices(world_, goal_object_, agent, carry_length, level, params_);
}

bool HybridManipulation::place_around_corner(ManipulationState& state, const Vec2& subgoal,
                                             int level, const Vec2& onward) {
  const Vec2 object = world_.body_position(goal_object_);
  // The two L-shaped detours along the object's own axes (the world's for an unturned object).
  const BodyBounds frame = body_frame_bounds(world_, goal_object_);
  const Vec2 move = frame.local(subgoal - object);
  if (std::min(std::abs(move.x()), std::abs(move.y())) < params_.corner_min_offset) return false;
  const Vec2 from = frame.local(object), to = frame.local(subgoal);
  const MovingShape footprint = MovingShape::object(goal_object_);
  for (const Vec2& corner : {Vec2(frame.axes * Vec2(to.x(), from.y())),
                             Vec2(frame.axes * Vec2(from.x(), to.y()))}) {
    if (deadline_.expired()) return false;
    if (!is_free(world_, footprint, corner, 0.0)) continue;
    ManipulationState trial = state;
    if (place_goal_object(trial, corner, {object, corner}, level, subgoal - corner) &&
        place_goal_object(trial, subgoal, {corner, subgoal}, level, onward)) {
      spdlog::debug("phase I: reached ({:.3f}, {:.3f}) around the corner ({:.3f}, {:.3f})",
                    subgoal.x(), subgoal.y(), corner.x(), corner.y());
      state = std::move(trial);
      return true;
    }
    world_.set_configuration(state.configuration);
  }
  return false;
}

std::vector<Vec2> HybridManipulation::sides_only_obstacles_keep_from(
    const ManipulationState& state) {
  if (scene_.movable_obstacles.empty()) return {};
  const Vec2 object = world_.body_position(goal_object_);
  const Vec2 carry = stuck_towards_ - object;
  if (carry.norm() < 1e-9) return {};
  // The carry's main axis in the object's frame: the one a corridor along its faces leaves it.
  const BodyBounds bounds = body_frame_bounds(world_, goal_object_);
  const Vec2 carry_along = bounds.local(carry);
  const int axis = main_axis(carry_along);
  const double sign = carry_along[axis] > 0.0 ? 1.0 : -1.0;
  BodyMask obstacles = 0;
  for (const int b : scene_.movable_obstacle_indices()) obstacles |= body_bit(b);
  const double tolerance = params_.komo.penetration_tolerance;
  const Vec2 agent = state.configuration.agent;
  std::optional<ReachabilityGrid> without_obstacles;
  std::vector<Vec2> sides;
  for (const double facing : {-sign, sign}) {
    const std::optional<Vec2> free_side = free_side_contact(
        world_, bounds, axis, facing, scene_.agent.radius, obstacles, tolerance);
    if (!free_side) continue;  // a wall
    const Vec2 side = *free_side;
    const bool reachable_now = !world_.disc_collides(side, scene_.agent.radius, 0, tolerance) &&
                               reachability().may_connect(agent, side);
    // The agent can get there: obstacles are not what stops it. Only at the side's middle does
    // that say the carry can be made (a place slid towards a wall is one the agent can stand on,
    // not one a carry along the axis keeps free: rooms-027 of scenes/generated failed where it
    // counted); slid off the middle, a reachable side is just not one to hand over.
    const bool at_middle =
        (side - side_middle(bounds, axis, facing, scene_.agent.radius)).norm() < 1e-12;
    if (reachable_now && at_middle) return {};
    if (reachable_now) continue;
    if (!without_obstacles) without_obstacles = reachability_.grid_without(world_, obstacles);
    if (without_obstacles->may_connect(agent, side)) sides.push_back(side);
  }
  if (!sides.empty())
    spdlog::debug("phase I: stuck carry towards ({:.3f}, {:.3f}): {} side(s) only movable "
                  "obstacles keep the agent from",
                  stuck_towards_.x(), stuck_towards_.y(), sides.size());
  return sides;
}

bool HybridManipulation::agent_can_get_to(const Vec2& agent, const Vec2& point) {
  if ((point - agent).norm() < 1e-9) return true;
  if (!reachability().may_connect(agent, point)) return false;
  RrtParameters rrt = params_.pick_path;
  rrt.seed = rng_();
  rrt.stop = deadline_.stop_condition();
  // The way must keep the clearance: a gap the agent fits through only to a millimetre is no
  // way for the Bi-RRT and the optimizer to come back through, nor is a lattice exit squeezing
  // along such a gap.
  rrt.motion_resolution = 2.0 * params_.trap_clearance;
  rrt.contact_exit_search_radius = 0.0;
  rrt.tries = params_.trap_tries;
  rrt.lattice_first = true;  // only whether a way exists is asked, not which
  return plan_agent_path(world_, agent, point, 0, rrt).found;
}

bool HybridManipulation::can_carry_on(const ManipulationState& state, const Vec2& onward) {
  if (onward.norm() < 1e-9) return true;  // the goal: nothing left to carry
  const Vec2 agent = state.configuration.agent;
  const MovingShape disc = MovingShape::agent(scene_.agent.radius);
  bool any_free = false;
  // Where this run started and the initial position; in a first run they are one place.
  std::vector<Vec2> homes{home_};
  if ((scene_.agent.position - home_).norm() >= 1e-9) homes.push_back(scene_.agent.position);
  for (const Vec2& home : homes) {
    if (!is_free(world_, disc, home, params_.komo.penetration_tolerance)) continue;
    any_free = true;
    if (agent_can_get_to(agent, home)) return true;
  }
  if (!any_free) return true;  // both covered (by the object, say): no evidence of a trap
  // Cut off from home, the agent is not shut in if it can still get behind the object and push
  // it on (along the onward carry's main axis in the object's frame): a carry
  // into a one-cell corridor leaves the way home plugged by the object itself until the object
  // is out at the far end.
  for (const Vec2& grasp : push_grasps(agent, onward))
    if (agent_can_get_to(agent, grasp)) return true;
  return false;
}

bool HybridManipulation::can_reach_turn_side(const Vec2& agent, int axis) {
  // The sides across `axis`: a push or a pull that turns the object off the axis it came along.
  const int across = 1 - axis;
  const BodyBounds bounds = body_frame_bounds(world_, goal_object_);
  for (const double sign : {-1.0, 1.0}) {
    const Vec2 side = side_middle(bounds, across, sign, scene_.agent.radius);
    if (world_.disc_collides(side, scene_.agent.radius, 0, params_.komo.penetration_tolerance))
      continue;
    if (agent_can_get_to(agent, side)) return true;
  }
  return false;
}

bool HybridManipulation::make_room(ManipulationState& state) {
  const Vec2 object = world_.body_position(goal_object_);
  const Vec2 agent = state.configuration.agent;
  // The way the object came; when it did not move on the last path, the way the agent pushes it.
  const Vec2 along = stuck_incoming_.norm() > 1e-9 ? stuck_incoming_ : Vec2(object - agent);
  if (along.norm() < 1e-9) return false;
  const BodyBounds frame = body_frame_bounds(world_, goal_object_);
  const Vec2 along_local = frame.local(along);
  const int axis = main_axis(along_local);
  const Vec2 direction = (along_local[axis] > 0.0 ? 1.0 : -1.0) * frame.axis(axis);
  if (can_reach_turn_side(agent, axis)) return false;  // the object is not what stops the turn
  const double diameter = 2.0 * scene_.agent.radius;
  const double step = params_.room_step_diameters * diameter;
  const MovingShape footprint = MovingShape::object(goal_object_);
  const int finest = SegmanParameters::kGranularityLevels - 1;
  for (double distance = step; distance <= params_.room_max_diameters * diameter + 1e-9;
       distance += step) {
    if (deadline_.expired()) return false;
    const Vec2 target = object + distance * direction;
    if (!is_free(world_, footprint, target, 0.0)) break;  // something ahead: farther is no better
    ManipulationState trial = state;
    if (place_goal_object(trial, target, {object, target}, finest, direction) &&
        can_reach_turn_side(trial.configuration.agent, axis)) {
      spdlog::debug("phase I: made room: the goal object carried on {:.3f} m to ({:.3f}, {:.3f}) "
                    "lets the agent round it",
                    distance, target.x(), target.y());
      state = std::move(trial);
      ++counts_.tried;  // an inserted subgoal, as a corner is
      ++counts_.reached;
      return true;
    }
    world_.set_configuration(state.configuration);
  }
  return false;
}

std::vector<Vec2> HybridManipulation::push_grasps(const Vec2& agent, const Vec2& onward) const {
  const BodyBounds bounds = body_frame_bounds(world_, goal_object_);
  const Vec2 onward_along = bounds.local(onward);
  const int axis = main_axis(onward_along);
  const double behind = onward_along[axis] > 0.0 ? -1.0 : 1.0;
  std::vector<Vec2> grasps = grasp_candidates(world_, goal_object_, scene_.agent.radius, agent,
                                              params_.komo.penetration_tolerance,
                                              params_.komo.wall_clearance);
  // A push grasp lies beyond the side that faces away from the onward carry (its middle or an
  // end of its flat part: off the middle where a wall leaves room only there).
  std::erase_if(grasps, [&](const Vec2& grasp) {
    return behind * bounds.local(grasp - bounds.center)[axis] < bounds.half_size[axis];
  });
  return grasps;
}

}  // namespace segman
