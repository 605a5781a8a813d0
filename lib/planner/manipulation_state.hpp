// Where a SeGMan planning call stands: the configuration reached and the motion that reached it.
// Phase I extends it with the goal object's pick-and-places, Phase II with obstacle relocations
// (one state per search node). The World is shared: before working on a state, a phase puts the
// World in the state's configuration (World::set_configuration).
#pragma once

#include "optimization/pick_and_place.hpp"
#include "manipulation_plan/plan.hpp"
#include "world/world.hpp"

#include <string>
#include <vector>

namespace segman {

struct ManipulationState {
  Configuration configuration;
  Plan plan;  ///< the motion from the scene's initial configuration to `configuration`

  /// The scene's initial configuration, nothing done yet.
  static ManipulationState initial(const Scene& scene);
};

/// Appends the agent transit `agent_path` (which must start at the state's agent position) if the
/// validator accepts it from the state's configuration. Returns the validator's message when it
/// does not (state unchanged), "" on success.
std::string commit_transit(ManipulationState& state, const Scene& scene,
                           const std::vector<Vec2>& agent_path);

/// Appends a feasible pick-and-place (reach + carry) if the validator accepts it from the state's
/// configuration, and moves the carried body in the state and in `world`. Returns the
/// validator's message when it does not (nothing changed), "" on success. This is where every
/// optimizer result meets the independent validator, so an accepted state is always valid.
std::string commit_pick_and_place(ManipulationState& state, World& world, const Scene& scene,
                                  const PickAndPlaceResult& result);

}  // namespace segman
