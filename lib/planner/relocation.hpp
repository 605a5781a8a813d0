// One obstacle relocation (paper IV-B.5): a pick-and-place of a movable body towards a subgoal
// with a soft positionDiff, so that an infeasible subgoal still moves the body as near as the
// world allows, committed through the validator on a copy of the state. Phase II expands its
// nodes with it; the baselines of Table I (H-MaP's relocation strategy, Levit's subproblems)
// relocate obstacles with the same primitive, so the planners differ only in where they ask a
// body to go.
#pragma once

#include "optimization/komo_parameters.hpp"
#include "optimization/pick_and_place.hpp"
#include "planner/manipulation_state.hpp"
#include "planner/phase2/phase2_parameters.hpp"

#include <optional>
#include <random>
#include <string>

namespace segman {

struct Relocation {
  /// `base` extended by the reach and the carry; empty when the relocation failed.
  std::optional<ManipulationState> moved;
  std::string reason;          ///< why it failed (empty on success)
  Vec2 placed = Vec2::Zero();  ///< where the body ended (success only)
};

/// Solves `problem` from `base` (problem.agent_start must be base's agent) and commits the result
/// through the validator on a copy of `base`. Fails when the optimizer finds no feasible motion,
/// when the body would move less than `min_motion` (metres: the configuration would not change)
/// or when the validator rejects the motion. Leaves `world` in the configuration of the result
/// (moved, or base when failed).
Relocation commit_relocation(World& world, const Scene& scene, const ManipulationState& base,
                             const PickAndPlaceProblem& problem, const KomoParameters& komo,
                             std::mt19937_64& rng, double min_motion);

/// The soft relocation of IV-B.5: `body` from its position in `base` towards `subgoal` with
/// Phase2Parameters::relocation_slices steps per phase, relocation_position_weight on the soft
/// positionDiff, `komo`'s attempts and min_relocation (commit_relocation).
Relocation relocate_by_pick_and_place(World& world, const Scene& scene,
                                      const ManipulationState& base, int body,
                                      const Vec2& subgoal, const Phase2Parameters& p2,
                                      const KomoParameters& komo, std::mt19937_64& rng);

}  // namespace segman
