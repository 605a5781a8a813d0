// What the end-to-end planner tests share: the task scenes, and a solve that must succeed with a
// plan the independent validator accepts.
#pragma once

#include "generator/families.hpp"
#include "manipulation_plan/validator.hpp"
#include "planner/planner.hpp"
#include "scene/scene_json.hpp"

#include <catch2/catch.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace segman::test {

/// scenes/<name>.json.
inline Scene task(const std::string& name) {
  return load_scene(std::string(SEGMAN_SCENES_DIR) + "/" + name + ".json");
}

/// A scene drawn on the generator's lattice (0.3 m cells, 0.135 m agent, 0.18 m goal object and
/// boxes; generator/cell_puzzle.hpp for the characters), for hand-built regression scenes.
inline Scene lattice_scene(const std::string& name, const std::vector<std::string>& rows) {
  const generator::CellPuzzle puzzle = generator::cell_puzzle_from_rows(rows);
  Scene scene = generator::scene_from_puzzle(puzzle, generator::LatticeParameters{});
  scene.task = name;
  scene.paper_name = name;
  scene.category = puzzle.boxes.empty() ? "no-obstacle" : "with-obstacle";
  scene.source = "hand-drawn lattice (tests)";
  return scene;
}

/// Solves `scene` with `planner` and `seed` (a 120 s deadline), requires a Solved outcome the
/// validator accepts, returns the plan.
/// The planning deadline of a test: a safety net against a hang, not a speed target. The
/// sanitizer build runs several times slower (docs/testing.md, "Sanitizers"), and on a loaded
/// CI machine Levit on Two Blocks once took 127 s there.
#ifdef SEGMAN_SANITIZE
inline constexpr double kTestDeadlineS = 600.0;
#else
inline constexpr double kTestDeadlineS = 120.0;
#endif

inline Plan solved_plan(Planner& planner, const Scene& scene, std::uint64_t seed) {
  const PlanningOutcome outcome = planner.solve(scene, seed, Deadline(kTestDeadlineS));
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
