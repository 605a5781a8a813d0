#include "planner/relocation.hpp"

namespace segman {

Relocation commit_relocation(World& world, const Scene& scene, const ManipulationState& base,
                             const PickAndPlaceProblem& problem, const KomoParameters& komo,
                             std::mt19937_64& rng, double min_motion) {
  Relocation relocation;
  world.set_configuration(base.configuration);
  const PickAndPlaceResult result = solve_pick_and_place(world, problem, rng, komo);
  if (!result.feasible) {
    relocation.reason = result.reason;
    return relocation;
  }
  if ((result.object_final - base.configuration.bodies[problem.body]).norm() < min_motion) {
    relocation.reason = "the object stayed where it was";
    return relocation;
  }
  ManipulationState moved = base;
  if (std::string rejected = commit_pick_and_place(moved, world, scene, result);
      !rejected.empty()) {
    relocation.reason = "validator: " + rejected;
    return relocation;
  }
  relocation.placed = result.object_final;
  relocation.moved = std::move(moved);
  return relocation;
}

Relocation relocate_by_pick_and_place(World& world, const Scene& scene,
                                      const ManipulationState& base, int body,
                                      const Vec2& subgoal, const Phase2Parameters& p2,
                                      const KomoParameters& komo, std::mt19937_64& rng) {
  PickAndPlaceProblem problem;
  problem.agent_start = base.configuration.agent;
  problem.body = body;
  problem.subgoal = subgoal;
  problem.slices = p2.relocation_slices;
  problem.placement = Placement::Soft;  // IV-B.5: near an infeasible subgoal is good enough
  problem.placement_weight = p2.relocation_position_weight;
  return commit_relocation(world, scene, base, problem, komo, rng, p2.min_relocation);
}

}  // namespace segman
