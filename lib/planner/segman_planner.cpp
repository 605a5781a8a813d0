#include "planner/segman_planner.hpp"

#include "planner/manipulation_state.hpp"
#include "planner/phase1/hybrid_manipulation.hpp"
#include "planner/phase2/obstacle_removal.hpp"
#include "world/world.hpp"

#include <spdlog/spdlog.h>

#include <random>

namespace segman {

namespace {

PlanningOutcome not_solved(PlanningOutcome::Status status, std::string reason) {
  PlanningOutcome outcome;
  outcome.status = status;
  outcome.reason = std::move(reason);
  return outcome;
}

}  // namespace

PlanningOutcome SegmanPlanner::solve(const Scene& scene, std::uint64_t seed,
                                     const Deadline& deadline) {
  trace_ = SearchTrace{scene.task, seed, {}};
  PlanningOutcome outcome = plan(scene, seed, deadline);
  if (!search_dump_.empty()) save_search_trace(trace_, search_dump_);
  return outcome;
}

PlanningOutcome SegmanPlanner::plan(const Scene& scene, std::uint64_t seed,
                                    const Deadline& deadline) {
  using Kind = PhaseOneOutcome::Kind;
  using Status = PlanningOutcome::Status;
  World world(scene);
  std::mt19937_64 rng(seed);
  ManipulationState state = ManipulationState::initial(scene);
  HybridManipulation phase_one(scene, world, params_, rng, deadline);
  ObstacleRemoval phase_two(scene, world, params_, rng, deadline);
  phase_two.set_record_pictures(!search_dump_.empty());

  // Phase I from the current state; at each blockage by movable obstacles, Phase II from the
  // state Phase I stopped in, then Phase I again from the configuration Phase II reached (its
  // relocations are part of the state's plan). Lock and Slot are blocked more than once.
  for (int round = 0;; ++round) {
    const PhaseOneOutcome result = phase_one.run(state);
    switch (result.kind) {
      case Kind::Reached: {
        PlanningOutcome outcome;
        outcome.status = Status::Solved;
        outcome.plan = std::move(state.plan);
        outcome.plan.planner = name();
        outcome.plan.seed = seed;
        return outcome;
      }
      case Kind::Timeout: return not_solved(Status::Timeout, result.reason);
      case Kind::Failed: return not_solved(Status::Failed, result.reason);
      case Kind::AgentCannotReachGoalObject:
      case Kind::NoObjectPath: break;
    }
    if (scene.movable_obstacles.empty())
      return not_solved(Status::Failed, result.reason + " (no movable obstacles)");
    if (round >= params_.phase2.max_removal_rounds)
      return not_solved(Status::Failed,
                        result.reason + " (obstacle removal round limit " +
                            std::to_string(params_.phase2.max_removal_rounds) + " reached)");
    const BlockedPath blocked = result.kind == Kind::AgentCannotReachGoalObject
                                    ? BlockedPath::AgentToGoalObject
                                    : BlockedPath::GoalObjectToGoal;
    spdlog::debug("segman: {}; obstacle removal round {}", result.reason, round);
    const ObstacleRemovalOutcome removal = phase_two.run(state, blocked);
    trace_.rounds.push_back(phase_two.record());
    trace_.rounds.back().round = round;
    switch (removal.status) {
      case ObstacleRemovalOutcome::Status::Cleared: break;
      case ObstacleRemovalOutcome::Status::Timeout:
        return not_solved(Status::Timeout, "obstacle removal: " + removal.reason);
      case ObstacleRemovalOutcome::Status::Failed:
        return not_solved(Status::Failed,
                          result.reason + "; obstacle removal failed: " + removal.reason);
    }
    spdlog::debug("segman: round {} cleared the path with {} relocations in {} expansions", round,
                  removal.relocations, removal.expansions);
    state = removal.state;  // the World is already in its configuration
  }
}

}  // namespace segman
