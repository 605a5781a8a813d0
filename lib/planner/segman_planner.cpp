#include "planner/segman_planner.hpp"

#include "parameter_table/parameter_table.hpp"

#include "planner/blockage_rounds.hpp"
#include "planner/manipulation_state.hpp"
#include "planner/pick_and_place_merging.hpp"
#include "planner/phase1/hybrid_manipulation.hpp"
#include "planner/phase2/obstacle_removal.hpp"
#include "world/world.hpp"

#include <spdlog/spdlog.h>

#include <random>

namespace segman {

PlanningOutcome SegmanPlanner::solve(const Scene& scene, std::uint64_t seed,
                                     const Deadline& deadline) {
  trace_ = SearchTrace{scene.task, seed, {}};
  PlanningOutcome outcome = plan(scene, seed, deadline);
  if (!search_dump_.empty()) save_search_trace(trace_, search_dump_);
  return outcome;
}

PlanningOutcome SegmanPlanner::plan(const Scene& scene, std::uint64_t seed,
                                    const Deadline& deadline) {
  using Status = PlanningOutcome::Status;
  std::mt19937_64 rng(seed);
  PlanningOutcome outcome;
  for (attempts_ = 1;; ++attempts_) {
    trace_.rounds.clear();  // the trace is the last attempt's
    outcome = plan_once(scene, seed, rng, deadline);
    if (outcome.status != Status::Failed || !outcome.retry_may_help ||
        attempts_ > params_.max_restarts || deadline.expired())
      break;
    spdlog::debug("segman: attempt {} failed ({}); starting again from the initial state",
                  attempts_, outcome.reason);
  }
  return outcome;
}

PlanningOutcome SegmanPlanner::plan_once(const Scene& scene, std::uint64_t seed,
                                         std::mt19937_64& rng, const Deadline& deadline) {
  using Status = PlanningOutcome::Status;
  World world(scene);
  HybridManipulation phase_one(scene, world, params_, rng, deadline, params_.subgoal_policy);
  ObstacleRemoval phase_two(scene, world, params_, rng, deadline);
  phase_two.set_record_pictures(!search_dump_.empty());

  // At each blockage by movable obstacles, Phase II from the state Phase I stopped in; Phase I
  // continues from the configuration Phase II reached (its relocations are part of the plan).
  const ClearBlockage obstacle_removal = [&](ManipulationState& state, const Blockage& blocked,
                                             int round) -> std::optional<ClearingFailure> {
    const ObstacleRemovalOutcome removal = phase_two.run(state, blocked);
    trace_.rounds.push_back(phase_two.record());
    trace_.rounds.back().round = round;
    switch (removal.status) {
      case ObstacleRemovalOutcome::Status::Cleared: break;
      case ObstacleRemovalOutcome::Status::Timeout:
        return ClearingFailure{Status::Timeout, "obstacle removal: " + removal.reason};
      case ObstacleRemovalOutcome::Status::Failed:
        return ClearingFailure{Status::Failed, "obstacle removal failed: " + removal.reason};
    }
    spdlog::debug("segman: round {} cleared the path with {} relocations in {} expansions", round,
                  removal.relocations, removal.expansions);
    state = removal.state;  // the World is already in its configuration
    if (removal.room_at_stuck_places) phase_one.forget_stuck_places();
    return std::nullopt;
  };
  PlanningOutcome outcome = solve_in_blockage_rounds(
      scene, phase_one, ManipulationState::initial(scene), params_.phase2.max_removal_rounds,
      obstacle_removal, name(), seed);
  // Plan shortening (pick_and_place_merging.hpp): the same motion, fewer pick-and-places.
  if (outcome.status == Status::Solved && params_.merge_pick_and_places) {
    const int before = outcome.plan.pnp_count();
    const MergeCounts merging =
        merge_pick_and_places(scene, world, outcome.plan, params_, rng, deadline);
    spdlog::debug("segman: {} merges in {} attempts took the plan from {} to {} pick-and-places",
                  merging.merged, merging.attempts, before, outcome.plan.pnp_count());
  }
  return outcome;
}

nlohmann::ordered_json SegmanPlanner::parameters_json(bool describe) const {
  return parameters_to_json(params_, describe);
}

}  // namespace segman
