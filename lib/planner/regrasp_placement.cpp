#include "planner/regrasp_placement.hpp"

#include "motion/bi_rrt.hpp"
#include "motion/shortest_path.hpp"
#include "optimization/grasp.hpp"
#include "manipulation_plan/polyline.hpp"
#include "planner/phase1/adaptive_subgoal_selection.hpp"
#include "planner/phase1/object_path.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>

namespace segman {

namespace {

/// solve_pick_and_place, then commit_pick_and_place (the validator) when feasible, unless
/// `accept` refuses the result (then the state and the World are left as they were).
bool solve_and_commit(World& world, const Scene& scene, ManipulationState& state,
                      const PickAndPlaceProblem& problem, const KomoParameters& komo,
                      std::mt19937_64& rng, const PlacementCheck& accept) {
  const PickAndPlaceResult result = solve_pick_and_place(world, problem, rng, komo);
  if (!result.feasible) {
    spdlog::debug("pick-and-place of '{}' to ({:.3f}, {:.3f}) infeasible: {}",
                  scene.bodies[problem.body].name, problem.subgoal.x(), problem.subgoal.y(),
                  result.reason);
    return false;
  }
  ManipulationState trial = state;
  if (const std::string rejected = commit_pick_and_place(trial, world, scene, result);
      !rejected.empty()) {
    spdlog::warn("a feasible pick-and-place was rejected by the validator: {}", rejected);
    return false;
  }
  if (accept && !accept(trial)) {
    world.set_configuration(state.configuration);
    return false;
  }
  state = std::move(trial);
  return true;
}

}  // namespace

bool place_with_regrasps(World& world, const Scene& scene, ManipulationState& state,
                         PickAndPlaceProblem problem, const SegmanParameters& params,
                         std::mt19937_64& rng, const Deadline& deadline,
                         const TransitScreen& screen, const PlacementCheck& accept,
                         int max_regrasps) {
  if (deadline.expired()) return false;
  if (!problem.reach_screen) problem.reach_screen = screen;
  if (solve_and_commit(world, scene, state, problem, params.komo, rng, accept)) return true;

  // One attempt per grasp: the grasp is given, retries from other sides are what the transits
  // are for.
  KomoParameters single_attempt = params.komo;
  single_attempt.pick_and_place_retries = 0;
  const Vec2 agent = state.configuration.agent;
  int regrasps = 0;
  for (const Vec2& grasp : ranked_grasps(world, problem, params.komo)) {
    if (deadline.expired()) return false;
    if (max_regrasps >= 0 && regrasps >= max_regrasps) return false;
    if ((grasp - agent).norm() < params.regrasp_min_distance) continue;  // the grasp just tried
    if (screen && !screen(agent, grasp)) {
      spdlog::debug("regrasp at ({:.3f}, {:.3f}): not in the agent's free component", grasp.x(),
                    grasp.y());
      continue;
    }
    RrtParameters rrt = params.pick_path;
    rrt.seed = rng();
    rrt.stop = deadline.stop_condition();
    const PathResult path = plan_agent_path(world, agent, grasp, 0, rrt);
    if (!path.found) {
      spdlog::debug("regrasp at ({:.3f}, {:.3f}): no transit from ({:.3f}, {:.3f}) ({})",
                    grasp.x(), grasp.y(), agent.x(), agent.y(), path.failure);
      continue;
    }
    ManipulationState trial = state;
    if (const std::string rejected = commit_transit(trial, scene, path.waypoints);
        !rejected.empty()) {
      spdlog::debug("regrasp transit rejected by the validator: {}", rejected);
      continue;
    }
    problem.agent_start = grasp;
    problem.grasp_guess = grasp;
    ++regrasps;
    if (solve_and_commit(world, scene, trial, problem, single_attempt, rng, accept)) {
      spdlog::debug("regrasped at ({:.3f}, {:.3f}) through the free space", grasp.x(), grasp.y());
      state = std::move(trial);
      return true;
    }
  }
  return false;
}

int pick_and_place_slices(const World& world, int body, const Vec2& agent, double carry_length,
                          int level, const SegmanParameters& params) {
  // The reach is at least the gap between the agent and the body's bounding circle.
  const BodyBounds bounds = body_bounds(world, body);
  const double reach = std::max(0.0, (agent - bounds.center).norm() - bounds.half_size.norm() -
                                         world.scene().agent.radius);
  const int needed = static_cast<int>(std::ceil(std::max(reach, carry_length) / params.slice_step));
  return std::clamp(needed, params.min_slices, params.slices[level]);
}

RouteFollowing follow_regrasp_route(World& world, const Scene& scene, ManipulationState& state,
                                    int body, const RegraspRoute& route,
                                    const SegmanParameters& params, std::mt19937_64& rng,
                                    const Deadline& deadline, const TransitScreen& screen) {
  RouteFollowing following;
  const int finest = SegmanParameters::kGranularityLevels - 1;
  ManipulationState trial = state;
  const auto fail = [&](std::size_t leg, const char* why) {
    spdlog::debug("route of '{}': leg {} of {} not followed ({})", scene.bodies[body].name,
                  leg + 1, route.legs.size(), why);
    world.set_configuration(state.configuration);
    return following;
  };
  for (std::size_t l = 0; l < route.legs.size(); ++l) {
    if (deadline.expired()) return fail(l, "deadline");
    const RouteLeg& leg = route.legs[l];
    // To the leg's grasp first: the reach of a pick-and-place only bends a motion locally. The
    // route's grasp is a face middle or end as its search saw it; slid off the walls like every
    // grasp candidate (maze-021 seed 1: the grasp 0.3 mm into a corridor wall, and the plan too).
    const Vec2 grasp = slid_off_walls_or_kept(world, body, scene.agent.radius,
                                              world.body_position(body) + leg.grasp_offset,
                                              params.komo.wall_clearance,
                                              params.komo.penetration_tolerance);
    if ((grasp - trial.configuration.agent).norm() > params.regrasp_min_distance) {
      RrtParameters rrt = params.pick_path;
      rrt.seed = rng();
      rrt.stop = deadline.stop_condition();
      PathResult transit = plan_agent_path(world, trial.configuration.agent, grasp, 0, rrt);
      if (!transit.found) {
        // The route's way round is often a long walk through one-cell corridors, where the
        // Bi-RRT's budget runs out: the shortest path among the configuration-space obstacles,
        // keeping the Bi-RRT's clearance wherever the corridor leaves room for it.
        Segment walk;
        walk.agent_path = {trial.configuration.agent, grasp};
        const PolygonPath shortest =
            shortest_path_keeping(segment_space(scene, trial.configuration, walk),
                                  trial.configuration.agent, grasp, rrt.clearance);
        transit.found = shortest.found;
        transit.waypoints = shortest.points;
      }
      if (!transit.found) return fail(l, "no transit to the grasp");
      if (!commit_transit(trial, scene, transit.waypoints).empty())
        return fail(l, "the transit to the grasp was rejected by the validator");
    }
    const ObjectPath path(leg.object_path);
    const std::vector<double> subgoals = path.subgoal_arc_lengths(params.subgoal_spacing[finest]);
    const std::optional<Vec2> next_grasp =
        l + 1 < route.legs.size()
            ? std::optional<Vec2>(leg.object_path.back() + route.legs[l + 1].grasp_offset)
            : std::nullopt;
    const auto try_subgoal = [&](int from, int to) {
      if (deadline.expired()) return false;
      PickAndPlaceProblem problem;
      problem.agent_start = trial.configuration.agent;
      problem.body = body;
      problem.subgoal = path.at(subgoals[to]);
      problem.object_path_guess = path.between(subgoals[from], subgoals[to]);
      problem.slices = pick_and_place_slices(world, body, problem.agent_start,
                                             path_length(problem.object_path_guess), finest, params);
      problem.placement = Placement::Hard;
      problem.grasp_guess = world.body_position(body) + leg.grasp_offset;
      const bool leg_end = to + 1 == static_cast<int>(subgoals.size());
      return place_with_regrasps(world, scene, trial, problem, params, rng, deadline, screen,
                                 [&](const ManipulationState& placed) {
                                   return !leg_end || !next_grasp || !screen ||
                                          screen(placed.configuration.agent, *next_grasp);
                                 });
    };
    const SubgoalSelection selection = select_subgoals_adaptively(
        static_cast<int>(subgoals.size()), params.step_increment_threshold, try_subgoal,
        [&] { return deadline.expired(); });
    following.tried += static_cast<int>(selection.tried.size());
    following.reached_subgoals += static_cast<int>(selection.reached.size());
    if (!selection.reached_goal) return fail(l, "a subgoal of the leg was infeasible");
  }
  state = std::move(trial);
  following.reached = true;
  return following;
}

}  // namespace segman
