// SeGMan end to end: Phase I on no-obstacle tasks, every plan replayed by the
// independent validator; the same seed gives the same plan; a task that cannot be solved fails
// cleanly before its deadline.
#include "manipulation_plan/plan_json.hpp"
#include "manipulation_plan/validator.hpp"
#include "planner/segman_planner.hpp"
#include "planner_test_support.hpp"
#include "scene/scene_json.hpp"
#include "scene/scene_transform.hpp"

#include <catch2/catch.hpp>

#include <chrono>
#include <string>

using namespace segman;
using segman::test::task;

namespace {

/// SeGMan's solve of `scene` with `seed`, validated (test::solved_plan).
Plan solved_plan(const Scene& scene, std::uint64_t seed) {
  SegmanPlanner planner;
  return test::solved_plan(planner, scene, seed);
}

}  // namespace

TEST_CASE("Corner is solved with a validated plan, the same one for the same seed",
          "[planner][segman]") {
  const Scene scene = task("corner");
  const Plan first = solved_plan(scene, 3);
  CHECK(first.pnp_count() >= 1);
  const Plan second = solved_plan(scene, 3);
  CHECK(plan_to_json(first) == plan_to_json(second));
}

TEST_CASE("Maze Easy: the goal object goes round the corridor turn", "[planner][segman]") {
  // The turn at the crossing needs a regrasp from below through the vertical corridor; a pull
  // into the corridor would shut the agent in (HybridManipulation::can_carry_on).
  const Plan plan = solved_plan(task("maze-easy"), 3);
  CHECK(plan.pnp_count() >= 2);
}

TEST_CASE("Maze Easy turned by 15 degrees takes the regrasps of the unturned task",
          "[planner][segman][planar]") {
  // Phase I's push grasps, corner detours and turn sides are taken along the goal object's own
  // axes (body_frame_bounds). Along the world's, the turned task's regrasps landed on the far
  // side of the object, out of the agent's reach: 9 + 6 + 8 pick-and-places at seeds 2-4
  // against the unturned task's 4 + 4 + 4; along the object's, 4 + 3 + 4.
  const Scene unturned = task("maze-easy");
  const Scene turned = transform_scene(unturned, PlaneTransform{15.0, false, Vec2::Zero()});
  int pnp_unturned = 0, pnp_turned = 0;
  for (const std::uint64_t seed : {2, 3, 4}) {
    pnp_unturned += solved_plan(unturned, seed).pnp_count();
    pnp_turned += solved_plan(turned, seed).pnp_count();
  }
  CHECK(pnp_turned <= pnp_unturned + 2);
}

TEST_CASE("Maze Hard: the goal object creeps up through the crossing", "[planner][segman]") {
  // The agent does not fit into the vertical corridor: the object is lifted a few centimetres
  // per pick-and-place from its side until the agent can get under it.
  const Plan plan = solved_plan(task("maze"), 3);
  CHECK(plan.pnp_count() >= 10);
}

TEST_CASE("a goal walled off fails cleanly before the deadline", "[planner][segman]") {
  Scene scene = task("corner");
  // A closed box of walls round the goal: no object path exists, and no movable obstacle could
  // open one.
  const Vec2 g = scene.goal.center;
  const auto wall = [](const std::string& name, Vec2 centre, Vec2 size) {
    return NamedBox{name, RoundedBox{centre, size, 0.02}};
  };
  scene.walls.push_back(wall("cage_n", g + Vec2(0.0, 0.3), Vec2(0.7, 0.1)));
  scene.walls.push_back(wall("cage_s", g + Vec2(0.0, -0.3), Vec2(0.7, 0.1)));
  scene.walls.push_back(wall("cage_e", g + Vec2(0.3, 0.0), Vec2(0.1, 0.7)));
  scene.walls.push_back(wall("cage_w", g + Vec2(-0.3, 0.0), Vec2(0.1, 0.7)));
  SegmanPlanner planner;
  const auto begin = std::chrono::steady_clock::now();
  const PlanningOutcome outcome = planner.solve(scene, 1, Deadline(30.0));
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
  CHECK(outcome.status != PlanningOutcome::Status::Solved);
  CHECK_FALSE(outcome.reason.empty());
  CHECK(seconds < 35.0);  // a bound on the deadline logic, not a speed target
  // Nothing could be moved and no path exists: starting again cannot help.
  CHECK_FALSE(outcome.retry_may_help);
  CHECK(planner.attempts() == 1);
}

TEST_CASE("a failure that a spent budget caused starts again, max_restarts times",
          "[planner][segman]") {
  // With no Phase I outer iteration allowed, every attempt fails at once on its iteration limit:
  // the planner must try 1 + max_restarts times, then report that failure.
  SegmanParameters params;
  params.max_outer_iterations = 0;
  params.max_restarts = 3;
  SegmanPlanner planner(params);
  const PlanningOutcome outcome = planner.solve(task("corner"), 1, Deadline(30.0));
  CHECK(outcome.status == PlanningOutcome::Status::Failed);
  CHECK(outcome.reason == "Phase I iteration limit (0) reached");
  CHECK(outcome.retry_may_help);
  CHECK(planner.attempts() == 4);
  // Restarts off: the paper's single attempt.
  params.max_restarts = 0;
  SegmanPlanner single(params);
  CHECK(single.solve(task("corner"), 1, Deadline(30.0)).status == PlanningOutcome::Status::Failed);
  CHECK(single.attempts() == 1);
}
