#include "planner/manipulation_state.hpp"

#include "manipulation_plan/validator.hpp"

namespace segman {

ManipulationState ManipulationState::initial(const Scene& scene) {
  ManipulationState state;
  state.configuration = scene.initial_configuration();
  state.plan.task = scene.task;
  return state;
}

std::string commit_transit(ManipulationState& state, const Scene& scene,
                           const std::vector<Vec2>& agent_path) {
  Segment transit;
  transit.kind = Segment::Kind::Transit;
  transit.agent_path = agent_path;
  const ValidationResult check = validate_continuation(scene, state.configuration, {transit});
  if (!check.valid) return check.summary;
  state.plan.append(std::move(transit));
  state.configuration.agent = agent_path.back();
  return "";
}

std::string commit_pick_and_place(ManipulationState& state, World& world, const Scene& scene,
                                  const PickAndPlaceResult& result) {
  std::vector<Segment> motion = to_plan_segments(result, scene);
  const ValidationResult check = validate_continuation(scene, state.configuration, motion);
  if (!check.valid) return check.summary;
  for (auto& segment : motion) state.plan.append(std::move(segment));
  state.configuration.agent = result.trajectory.back();
  state.configuration.bodies[result.body] = result.object_final;
  world.set_body_position(result.body, result.object_final);
  return "";
}

}  // namespace segman
