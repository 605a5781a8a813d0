#include "planner/regrasp_placement.hpp"

#include "motion/bi_rrt.hpp"

#include <spdlog/spdlog.h>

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

}  // namespace segman
