// The Corner task and plans on it worked out by hand, shared by the plan tests.
//
// Corner (scenes/corner.json, from the reference corner.g): the four outer walls only (inner
// faces at x, y = +-1.95), the agent disc r = 0.2 at the origin, the goal object `obj`
// (0.3 x 0.3, corner radius 0.02) in the corner at (1.6, -1.6), the goal centre in the opposite
// corner at (-1.6, 1.6).
//
// Why two transfers: the object sits 0.2 m from two walls, less than the agent's diameter, so the
// agent can only grasp it from above or from the left (offsets with y < 0 or x > 0); at the goal,
// 0.2 m from the other two walls, it can only be held from below or from the right (y > 0 or
// x < 0). No single rigid grasp serves both, so the plan regrasps in the middle of the arena:
//
//   0 transit : (0, 0) -> (1.6, -1.0) -> (1.6, -1.25)        touch obj's top face (-1.45 + 0.2)
//   1 transfer: obj, offset (0, -0.35), (1.6, -1.25) -> (0, 0.35)        obj (1.6,-1.6) -> (0, 0)
//   2 transit : (0, 0.35) -> (0, 0.45) -> (0.45, 0.45) -> (0.45, 0) -> (0.35, 0)
//               around the released obj with a 0.1 m gap, to touch its right face (0.15 + 0.2)
//   3 transfer: obj, offset (-0.35, 0), (0.35, 0) -> (-1.25, 1.6)      obj (0, 0) -> (-1.6, 1.6)
//
// Clearances: obj's faces stay >= 0.2 m from the walls (0.15 half size, 1.6 + 0.15 = 1.75);
// the agent ends at (-1.25, 1.6), its disc reaching y = 1.8 < 1.95.
// Agent path length: |(1.6,-1)| + 0.25 + 2|(1.6,1.6)| + 0.1 + 0.45 + 0.45 + 0.1 = 7.7622 m.
#pragma once

#include "manipulation_plan/plan.hpp"
#include "scene/scene.hpp"
#include "scene/scene_json.hpp"

#include <cmath>

namespace segman::test {

/// The committed scenes/corner.json: the scene users run (its geometry is checked against the
/// numbers above by validator_test.cpp).
inline Scene corner_scene() { return load_scene(SEGMAN_SCENES_DIR "/corner.json"); }

inline Segment transit(std::vector<Vec2> path) {
  return Segment{Segment::Kind::Transit, "", Vec2::Zero(), std::move(path)};
}
inline Segment transfer(const char* object, Vec2 offset, std::vector<Vec2> path) {
  return Segment{Segment::Kind::Transfer, object, offset, std::move(path)};
}

/// The four-segment valid plan described above.
inline Plan valid_corner_plan() {
  Plan plan;
  plan.task = "corner";
  plan.planner = "hand";
  plan.seed = 7;
  plan.planning_time_s = 0.0;
  plan.segments = {
      transit({{0.0, 0.0}, {1.6, -1.0}, {1.6, -1.25}}),
      transfer("obj", {0.0, -0.35}, {{1.6, -1.25}, {0.0, 0.35}}),
      transit({{0.0, 0.35}, {0.0, 0.45}, {0.45, 0.45}, {0.45, 0.0}, {0.35, 0.0}}),
      transfer("obj", {-0.35, 0.0}, {{0.35, 0.0}, {-1.25, 1.6}}),
  };
  return plan;
}

inline double valid_corner_plan_length() {
  return std::hypot(1.6, 1.0) + 0.25 + 2.0 * std::hypot(1.6, 1.6) + 0.1 + 0.45 + 0.45 + 0.1;
}

}  // namespace segman::test
