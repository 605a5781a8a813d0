// What the end-to-end planner tests share: the task scenes, and a solve that must succeed with a
// plan the independent validator accepts.
#pragma once

#include "plan/validator.hpp"
#include "planner/planner.hpp"
#include "scene/scene_json.hpp"

#include <catch2/catch.hpp>

#include <cstdint>
#include <string>

namespace segman::test {

/// scenes/<name>.json.
inline Scene task(const std::string& name) {
  return load_scene(std::string(SEGMAN_SCENES_DIR) + "/" + name + ".json");
}

/// Solves `scene` with `planner` and `seed` (a 120 s deadline), requires a Solved outcome the
/// validator accepts, returns the plan.
inline Plan solved_plan(Planner& planner, const Scene& scene, std::uint64_t seed) {
  const PlanningOutcome outcome = planner.solve(scene, seed, Deadline(120.0));
  INFO(planner.name() << " on " << scene.task << " seed " << seed << ": " << outcome.reason);
  REQUIRE(outcome.status == PlanningOutcome::Status::Solved);
  const ValidationResult validation = validate_plan(scene, outcome.plan);
  INFO(validation.summary);
  REQUIRE(validation.valid);
  return outcome.plan;
}

/// Transfers of anything but the goal object: the relocations of obstacles.
inline int obstacle_transfers(const Plan& plan, const Scene& scene) {
  int count = 0;
  for (const Segment& s : plan.segments)
    if (s.kind == Segment::Kind::Transfer && s.object != scene.goal_object) ++count;
  return count;
}

}  // namespace segman::test
