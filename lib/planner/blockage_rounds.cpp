#include "planner/blockage_rounds.hpp"

#include <spdlog/spdlog.h>

namespace segman {

PlanningOutcome not_solved(PlanningOutcome::Status status, std::string reason) {
  PlanningOutcome outcome;
  outcome.status = status;
  outcome.reason = std::move(reason);
  return outcome;
}

PlanningOutcome solve_in_blockage_rounds(const Scene& scene, HybridManipulation& phase_one,
                                         ManipulationState state, int max_rounds,
                                         const ClearBlockage& clear, const std::string& planner,
                                         std::uint64_t seed) {
  using Kind = PhaseOneOutcome::Kind;
  using Status = PlanningOutcome::Status;
  for (int round = 0;; ++round) {
    const PhaseOneOutcome result = phase_one.run(state);
    switch (result.kind) {
      case Kind::Reached: {
        PlanningOutcome outcome;
        outcome.status = Status::Solved;
        outcome.plan = std::move(state.plan);
        outcome.plan.planner = planner;
        outcome.plan.seed = seed;
        return outcome;
      }
      case Kind::Timeout: return not_solved(Status::Timeout, result.reason);
      case Kind::Failed: return not_solved(Status::Failed, result.reason);
      case Kind::AgentCannotReachGoalObject:
      case Kind::AgentCannotReachCarrySide:
      case Kind::NoObjectPath: break;
    }
    if (scene.movable_obstacles.empty()) {
      PlanningOutcome outcome = not_solved(Status::Failed, result.reason + " (no movable obstacles)");
      outcome.retry_may_help = false;  // the path searches end in the lattice's exhaustive search
      return outcome;
    }
    if (round >= max_rounds) {
      if (!result.phase_one_could_go_on)
        return not_solved(Status::Failed, result.reason + " (obstacle removal round limit " +
                                              std::to_string(max_rounds) + " reached)");
      // No round left for a stuck carry: Phase I goes on alone, as after a failed clearing.
      spdlog::debug("{}: {}; round limit reached, Phase I goes on without handing it over",
                    planner, result.reason);
      phase_one.keep_stuck_carries(/*for_good=*/true);
      continue;
    }
    Blockage blocked{result.kind == Kind::AgentCannotReachGoalObject ? BlockedPath::AgentToGoalObject
                           : result.kind == Kind::AgentCannotReachCarrySide
                               ? BlockedPath::AgentToCarrySide
                               : BlockedPath::GoalObjectToGoal,
                           result.avoid, result.sides};
    blocked.phase_one_could_go_on = result.phase_one_could_go_on;
    spdlog::debug("{}: {}; obstacle removal round {}", planner, result.reason, round);
    if (const std::optional<ClearingFailure> failure = clear(state, blocked, round)) {
      if (failure->status == Status::Timeout) return not_solved(Status::Timeout, failure->reason);
      if (!result.phase_one_could_go_on)
        return not_solved(failure->status, result.reason + "; " + failure->reason);
      // A stuck carry Phase I handed over early: the clearing failed, so Phase I goes on alone
      // from the same state (the World is back in its configuration).
      spdlog::debug("{}: {}; Phase I goes on without handing stuck carries over", planner,
                    failure->reason);
      phase_one.keep_stuck_carries();
    }
  }
}

}  // namespace segman
