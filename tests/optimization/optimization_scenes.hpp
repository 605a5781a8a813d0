// Scenes of the optimization tests: Corner (the committed scenes/corner.json) and small variants.
//
// Corner: the four outer walls only (inner faces at x, y = +-1.95), the agent disc r = 0.2 at the
// origin, the goal object `obj` (0.3 x 0.3, corner radius 0.02) in the corner at (1.6, -1.6),
// 0.2 m from two walls: the agent (diameter 0.4) can only touch it from the left (agent at
// x = 1.6 - 0.15 - 0.2 = 1.25) or from above (agent at y = -1.25).
#pragma once

#include "optimization/komo_parameters.hpp"
#include "manipulation_plan/plan.hpp"
#include "manipulation_plan/validator.hpp"
#include "scene/scene.hpp"
#include "scene/scene_json.hpp"

#include <string>
#include <utility>
#include <vector>

/// A Catch2 generator over both solvers of the k-order programs (a macro: GENERATE must be
/// expanded inside the test case).
#define SEGMAN_EACH_SOLVER \
  GENERATE(::segman::KomoParameters::Solver::Slsqp, \
           ::segman::KomoParameters::Solver::AugmentedLagrangian)

namespace segman::test {

inline Scene corner() { return load_scene(std::string(SEGMAN_SCENES_DIR) + "/corner.json"); }

/// Corner with an inner wall `divider` (0.1 x 2.4 at (0.3, -0.75), spanning y -1.95..0.45) that
/// the object must be carried around: from the corner, over the divider's top end, to the left.
inline Scene corner_with_divider() {
  Scene scene = corner();
  scene.walls.push_back(NamedBox{"divider", RoundedBox{Vec2(0.3, -0.75), Vec2(0.1, 2.4), 0.02}});
  return scene;
}

/// The default parameters with `solver`; the tests that are cheap run once per solver:
///   const KomoParameters params = test::with_solver(SEGMAN_EACH_SOLVER);
inline KomoParameters with_solver(KomoParameters::Solver solver) {
  KomoParameters params;
  params.solver = solver;
  return params;
}

/// The plan made of `segments` on `scene` with the agent starting at `agent_start` and the goal
/// moved to `goal` (so that the validator's goal check passes exactly when the object ends there).
inline ValidationResult validate_segments(Scene scene, const Vec2& agent_start, const Vec2& goal,
                                          std::vector<Segment> segments) {
  scene.agent.position = agent_start;
  scene.goal.center = goal;
  Plan plan;
  plan.task = scene.task;
  plan.planner = "optimization-test";
  for (Segment& segment : segments) plan.append(std::move(segment));
  return validate_plan(scene, plan);
}

}  // namespace segman::test
