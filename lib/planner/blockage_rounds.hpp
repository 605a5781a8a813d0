// The outer loop that SeGMan and H-MaP share: Phase I from the current state; where it is blocked
// by movable obstacles (type 0 or 1), the planner's own way of clearing the blockage, then Phase I
// again from the configuration reached, up to a number of rounds (Lock and Slot are blocked more
// than once).
#pragma once

#include "planner/manipulation_state.hpp"
#include "planner/phase1/hybrid_manipulation.hpp"
#include "planner/phase2/blocked_path.hpp"
#include "planner/planner.hpp"

#include <functional>
#include <optional>
#include <string>

namespace segman {

/// Why a blockage could not be cleared (empty: cleared, `state` extended and the World in its
/// configuration).
struct ClearingFailure {
  PlanningOutcome::Status status = PlanningOutcome::Status::Failed;
  std::string reason;
};
using ClearBlockage = std::function<std::optional<ClearingFailure>(
    ManipulationState& state, const Blockage& blocked, int round)>;

/// Runs the loop from `state` (the World in its configuration) with at most `max_rounds`
/// clearings. The outcome's plan is labelled with `planner` and `seed`.
PlanningOutcome solve_in_blockage_rounds(const Scene& scene, HybridManipulation& phase_one,
                                         ManipulationState state, int max_rounds,
                                         const ClearBlockage& clear, const std::string& planner,
                                         std::uint64_t seed);

/// An unsolved outcome.
PlanningOutcome not_solved(PlanningOutcome::Status status, std::string reason);

}  // namespace segman
