// Phase I's outer iterations (HybridManipulation::run, paper IV-A) on a goal the
// object can reach but the agent cannot carry it to: how many object paths each iteration plans.
#include "planner/manipulation_state.hpp"
#include "planner/phase1/hybrid_manipulation.hpp"
#include "planner_test_support.hpp"
#include "world/world.hpp"

#include <catch2/catch.hpp>

#include <random>

using namespace segman;

namespace {

/// Corner with its goal at the dead end of a tube along the top wall, 0.38 m high: the object
/// (0.30 m, 0.36 m as an object-as-agent footprint) fits, the agent (0.40 m) does not, so the
/// object can be pushed in only until the agent meets the tube's mouth, 0.7 m short of the goal.
Scene tube_scene() {
  Scene scene = test::task("corner");
  const double roof = 1.95, floor = roof - 0.38, mouth = -0.6, end = -1.95;
  scene.walls.push_back(NamedBox{
      "tube_floor", RoundedBox{Vec2(0.5 * (mouth + end), floor - 0.05), Vec2(mouth - end, 0.1), 0.0}});
  scene.goal.center = Vec2(-1.6, 0.5 * (roof + floor));
  return scene;
}

/// Object paths planned by one Phase I run on the tube scene with `iterations` outer iterations.
SubgoalCounts run_stuck(bool resume_at_finest_level, int iterations) {
  const Scene scene = tube_scene();
  SegmanParameters params;
  params.max_outer_iterations = iterations;
  params.resume_at_finest_level = resume_at_finest_level;
  World world(scene);
  std::mt19937_64 rng(1);
  const Deadline deadline(120.0);
  HybridManipulation phase1(scene, world, params, rng, deadline);
  ManipulationState state = ManipulationState::initial(scene);
  const PhaseOneOutcome outcome = phase1.run(state);
  INFO(outcome.reason);
  REQUIRE(outcome.kind == PhaseOneOutcome::Kind::Failed);  // the iteration limit, not a timeout
  return phase1.subgoal_counts();
}

}  // namespace

TEST_CASE("Phase I: after the first outer iteration, the next ones resume at the finest level",
          "[planner][phase1]") {
  // Iteration 1 runs levels 0, 1, 2 (stuck in the tube) and level 2 with a blocker ahead of the
  // object (no path: the blocker closes the tube): 4 object paths. Every later iteration starts
  // where the last one got stuck: level 2, then level 2 with the blocker: 2 object paths.
  CHECK(run_stuck(true, 3).object_paths == 4 + 2 + 2);
  CHECK(run_stuck(true, 1).object_paths == 4);
  // The reference's loop starts every iteration at level 0: 4 object paths each.
  CHECK(run_stuck(false, 3).object_paths == 3 * 4);
}
