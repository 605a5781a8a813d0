// The baselines of Table I end to end: each solves Corner for a fixed seed with a plan
// the independent validator accepts; H-MaP uses every waypoint of its object paths.
#include "manipulation_plan/plan_json.hpp"
#include "planner/baselines/hmap_planner.hpp"
#include "planner/baselines/levit_planner.hpp"
#include "planner_test_support.hpp"

#include <catch2/catch.hpp>

#include <string>

using namespace segman;

using test::solved_plan;
using test::task;

TEST_CASE("H-MaP solves Corner, one pick-and-place per waypoint reached", "[planner][hmap]") {
  HmapPlanner hmap;
  const Plan plan = solved_plan(hmap, task("corner"), 2);
  // Every waypoint of the object path is a subgoal: at 0.1 m apart, Corner's ~3 m path gives
  // dozens (the paper's H-MaP: 51.1 on average), against SeGMan's handful.
  CHECK(hmap.subgoal_counts().reached >= 20);
  CHECK(plan.pnp_count() == hmap.subgoal_counts().reached);
  CHECK(hmap.relocations() == 0);
  // Same seed, same plan.
  HmapPlanner again;
  CHECK(plan_to_json(solved_plan(again, task("corner"), 2)) == plan_to_json(plan));
}

TEST_CASE("Levit (random subgoals) solves Corner in a few subproblems", "[planner][levit]") {
  LevitPlanner levit(LevitPlanner::Subgoals::Random);
  const Plan plan = solved_plan(levit, task("corner"), 1);
  // Corner needs one turn: two carries (the paper's [1] Random: 2.0 on average).
  CHECK(plan.pnp_count() >= 2);
  CHECK(plan.pnp_count() <= 4);
  CHECK(levit.effort().solved_subproblems >= plan.pnp_count());
  LevitPlanner again(LevitPlanner::Subgoals::Random);
  CHECK(plan_to_json(solved_plan(again, task("corner"), 1)) == plan_to_json(plan));
}

TEST_CASE("Levit (bottleneck subgoals) solves Corner and Two Blocks", "[planner][levit]") {
  LevitPlanner levit(LevitPlanner::Subgoals::Bottleneck);
  CHECK(solved_plan(levit, task("corner"), 1).pnp_count() >= 2);
  // Two Blocks: the goal object's way is blocked by movable obstacles; the plan moves one.
  const Scene two_blocks = task("two-blocks");
  const Plan plan = solved_plan(levit, two_blocks, 1);
  CHECK(test::obstacle_transfers(plan, two_blocks) >= 1);
}
