// The reach screen of a pick-and-place (PickAndPlaceProblem::reach_screen): an attempt from a
// grasp the agent cannot get to is not run, and nothing else changes.
#include "motion/reachability_grid.hpp"
#include "optimization/pick_and_place.hpp"
#include "planner/segman_parameters.hpp"
#include "planner_test_support.hpp"
#include "time_breakdown/time_breakdown.hpp"
#include "world/world.hpp"

#include <catch2/catch.hpp>

#include <random>

using namespace segman;

namespace {

/// Corner (object 0.3 x 0.3 at (1.6, -1.6), 0.2 m from the right and bottom walls) with a pocket
/// above the object: a wall x 1.3..1.4 from y -1.35 up to -0.75 and a roof y -0.85..-0.75 from
/// it to the right wall. The grasp above the object, agent at (1.6, -1.25), fits in the pocket,
/// but the only way in is the 0.1 m gap between the object's top (y -1.45) and the wall's end:
/// no way for a 0.4 m agent. The grasp on the left, (1.25, -1.6), stays open.
Scene pocket_scene() {
  Scene scene = test::task("corner");
  scene.walls.push_back(NamedBox{"pocket_side", RoundedBox{Vec2(1.35, -1.05), Vec2(0.1, 0.6), 0.0}});
  scene.walls.push_back(NamedBox{"pocket_roof", RoundedBox{Vec2(1.625, -0.8), Vec2(0.65, 0.1), 0.0}});
  return scene;
}

}  // namespace

TEST_CASE("reach screen: an attempt from a grasp the agent cannot get to costs no solver run",
          "[planner][reach_screen]") {
  const Scene scene = pocket_scene();
  const World world(scene);
  const KomoParameters params;
  const ReachabilityGrid grid(world, 0, SegmanParameters{}.reachability_cell);
  const Vec2 pocket_grasp(1.6, -1.25);
  const Vec2 agent(0.5, -1.6);
  REQUIRE_FALSE(world.disc_collides(pocket_grasp, scene.agent.radius, body_bit(0), 1e-3));
  REQUIRE_FALSE(grid.may_connect(agent, pocket_grasp));
  REQUIRE(grid.may_connect(agent, Vec2(1.25, -1.6)));

  // Carried 0.15 m up: from the pocket grasp the carry itself is free (the agent ends 5 cm
  // under the roof), so only the reach fails. The first attempt is from the pocket grasp, the
  // retry from the best side (the left one: the pocket's is the given guess).
  PickAndPlaceProblem problem;
  problem.agent_start = agent;
  problem.body = scene.goal_object_index();
  problem.subgoal = Vec2(1.6, -1.45);
  problem.grasp_guess = pocket_grasp;

  reset_time_breakdown();
  std::mt19937_64 rng(1);
  const PickAndPlaceResult unscreened = solve_pick_and_place(world, problem, rng, params);
  const TimeBreakdown without = time_breakdown();

  problem.reach_screen = [&grid](const Vec2& a, const Vec2& b) { return grid.may_connect(a, b); };
  reset_time_breakdown();
  std::mt19937_64 rng_screened(1);
  const PickAndPlaceResult screened = solve_pick_and_place(world, problem, rng_screened, params);
  const TimeBreakdown with = time_breakdown();

  // Without the screen the first attempt is solved for and fails (the reach cannot enter the
  // pocket); with it, the first costs nothing. The retry is the same either way.
  CHECK(without.refused_unreachable_grasps == 0);
  CHECK(with.refused_unreachable_grasps == 1);
  CHECK(screened.feasible == unscreened.feasible);
  CHECK(unscreened.attempts == 2);
  CHECK(screened.attempts == 2);
  CHECK(with.solver_runs < without.solver_runs);
  CHECK(screened.evaluations < unscreened.evaluations);
  // The retry is the same problem from the same start: the same motion.
  CHECK(screened.trajectory == unscreened.trajectory);
  CHECK(screened.object_final.isApprox(unscreened.object_final));
}
