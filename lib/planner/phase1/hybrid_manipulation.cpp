#include "planner/phase1/hybrid_manipulation.hpp"

#include "motion/bi_rrt.hpp"
#include "optimization/grasp.hpp"
#include "optimization/pick_and_place.hpp"
#include "planner/phase1/adaptive_subgoal_selection.hpp"
#include "planner/phase1/object_path.hpp"
#include "planner/phase1/pick_plan.hpp"

#include <spdlog/spdlog.h>

#include <cmath>

namespace segman {

HybridManipulation::HybridManipulation(const Scene& scene, World& world,
                                       const SegmanParameters& params, std::mt19937_64& rng,
                                       const Deadline& deadline)
    : scene_(scene),
      world_(world),
      params_(params),
      rng_(rng),
      deadline_(deadline),
      goal_object_(scene.goal_object_index()) {}

PhaseOneOutcome HybridManipulation::run(ManipulationState& state) {
  using Kind = PhaseOneOutcome::Kind;
  for (int iteration = 0; iteration < params_.max_outer_iterations; ++iteration) {
    if (deadline_.expired()) return {Kind::Timeout, "deadline expired in Phase I"};
    // 1. Pick plan (IV-A.1).
    const PickPlan pick = find_pick_plan(world_, state.configuration.agent, goal_object_, 0,
                                         params_, rng_, deadline_);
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
    std::vector<RoundedBox> blockers;
    const int levels = SegmanParameters::kGranularityLevels;
    for (int attempt = 0; attempt <= levels; ++attempt) {
      const int level = std::min(attempt, levels - 1);
      if (attempt == levels) {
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
          if (attempt == 0 && blockers.empty())
            return {Kind::NoObjectPath, "no object path from the goal object to the goal"};
          attempt = levels;  // the blocker closed every route: back to a new pick plan
          break;
        case Following::Stuck: break;
      }
    }
    spdlog::debug("phase I: iteration {} could not follow the object path; new pick plan",
                  iteration);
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
    const bool feasible = place_goal_object(state, path.at(subgoals[to]),
                                            path.between(subgoals[from], subgoals[to]), level);
    spdlog::debug("phase I: subgoal {} of {} (step {}) {}", to, subgoals.size() - 1, to - from,
                  feasible ? "feasible" : "infeasible");
    return feasible;
  };
  const SubgoalSelection selection = select_subgoals_adaptively(
      static_cast<int>(subgoals.size()), params_.step_increment_threshold, try_subgoal,
      [this] { return deadline_.expired(); });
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
  double s = subgoals[last];
  while (s < path.length() && (path.at(s) - object).norm() < clearance) s += kSearchStep;
  stuck_at_ = path.at(s);
  return Following::Stuck;
}

bool HybridManipulation::place_goal_object(ManipulationState& state, const Vec2& subgoal,
                                           const std::vector<Vec2>& carry_guess, int level) {
  if (deadline_.expired()) return false;
  PickAndPlaceProblem problem;
  problem.agent_start = state.configuration.agent;
  problem.body = goal_object_;
  problem.subgoal = subgoal;
  problem.slices = params_.slices[level];
  problem.placement = Placement::Hard;
  problem.object_path_guess = carry_guess;
  if (solve_and_commit(state, problem)) return true;

  // The reach phase of one pick-and-place only bends the agent's motion locally. Where the carry
  // needs a grasp on another side of the object (a turn in a corridor), reach that side through
  // the free space first: a Bi-RRT transit to each free grasp, then the pick-and-place from it.
  const Vec2 agent = state.configuration.agent;
  for (const Vec2& grasp : grasp_candidates(world_, goal_object_, scene_.agent.radius, agent,
                                            params_.komo.penetration_tolerance)) {
    if (deadline_.expired()) return false;
    if ((grasp - agent).norm() < params_.regrasp_min_distance) continue;  // the grasp just tried
    RrtParameters rrt = params_.pick_path;
    rrt.seed = rng_();
    const PathResult path = plan_agent_path(world_, agent, grasp, 0, rrt);
    if (!path.found) continue;
    ManipulationState trial = state;
    if (!commit_transit(trial, scene_, path.waypoints).empty()) continue;
    problem.agent_start = grasp;
    problem.grasp_guess = grasp;
    if (solve_and_commit(trial, problem)) {
      spdlog::debug("phase I: regrasped at ({:.3f}, {:.3f}) through the free space", grasp.x(),
                    grasp.y());
      state = std::move(trial);
      return true;
    }
  }
  return false;
}

bool HybridManipulation::solve_and_commit(ManipulationState& state,
                                          const PickAndPlaceProblem& problem) {
  const PickAndPlaceResult result = solve_pick_and_place(world_, problem, rng_, params_.komo);
  if (!result.feasible) {
    spdlog::debug("phase I: pick-and-place to ({:.3f}, {:.3f}) infeasible: {}",
                  problem.subgoal.x(), problem.subgoal.y(), result.reason);
    return false;
  }
  if (const std::string rejected = commit_pick_and_place(state, world_, scene_, result);
      !rejected.empty()) {
    spdlog::warn("phase I: a feasible pick-and-place was rejected by the validator: {}", rejected);
    return false;
  }
  return true;
}

}  // namespace segman
