// Several goal objects in one scene (planner/multi_object/): the precedence measured on a
// hand-built scene, the order it forces, and every planner placing both objects there with a plan
// the validator accepts; a single-object scene planned exactly as by the planner itself.
#include "planner/baselines/hmap_planner.hpp"
#include "planner/multi_object/goal_object_sequence.hpp"
#include "planner/segman_planner.hpp"
#include "plan/plan_json.hpp"
#include "planner_test_support.hpp"

#include <catch2/catch.hpp>

using namespace segman;

namespace {

/// Two boxes right of a 2.4 m corridor (0.46 m wide, the only way west for a 0.3 m agent
/// with a 0.2 m box); goal1 lies in the corridor's middle, goal2 beyond its west end, so obj2's
/// only route runs through goal1: obj2 must be placed first, although obj1 is listed first.
Scene two_goals_corridor() {
  return load_scene(std::string(SEGMAN_TEST_DATA_DIR) + "/scene/two-goals-corridor.json");
}

}  // namespace

TEST_CASE("goal objects: obj2's route over goal1 puts obj2 first", "[planner][multi]") {
  const Scene scene = two_goals_corridor();
  const PlacementFacts facts = placement_facts(scene, {0, 1});
  REQUIRE(facts.routes.size() == 2);
  CHECK_FALSE(facts.routes[0].empty());
  CHECK_FALSE(facts.routes[1].empty());
  // obj1 (1.6, 1.2) goes round the block's corner into the corridor; obj2 (1.6, -1.2) through
  // all of it, longer than the 3.2 m straight line from its start to its goal.
  CHECK(facts.problem.carry[1] > 3.2);
  CHECK(facts.problem.precedences ==
        std::vector<Precedence>{{1, 0, Precedence::Why::GoalOnRoute}});
  const PlacementOrder order = choose_order(facts.problem);
  CHECK(order.order == std::vector<int>{1, 0});
  CHECK(order.dropped.empty());
}

TEST_CASE("goal objects: SeGMan and H-MaP place both, in the forced order, validated",
          "[planner][multi]") {
  const Scene scene = two_goals_corridor();
  SegmanPlanner segman;
  HmapPlanner hmap;
  for (Planner* planner : std::vector<Planner*>{&segman, &hmap}) {
    SequenceReport report;
    const PlanningOutcome outcome =
        plan_goal_objects(*planner, scene, 1, Deadline(test::kTestDeadlineS), &report);
    INFO(planner->name() << ": " << outcome.reason);
    REQUIRE(outcome.status == PlanningOutcome::Status::Solved);
    const ValidationResult validation = validate_plan(scene, outcome.plan);
    INFO(validation.summary);
    CHECK(validation.valid);
    CHECK(report.first_order == std::vector<int>{1, 0});
    REQUIRE(report.placements.size() == 2);
    CHECK(report.placements[0].object == "obj2");
    CHECK(report.placements[1].object == "obj1");
    CHECK(report.reorders == 0);
  }
}

TEST_CASE("goal objects: placing obj1 first would shut obj2 out", "[planner][multi]") {
  // The reason for the order, checked directly: with obj1 on goal1 and fixed, obj2 has no plan.
  const Scene scene = two_goals_corridor();
  Configuration config = scene.initial_configuration();
  config.bodies[scene.body_index("obj1")] = scene.goal.center;
  const Scene second = placement_scene(scene, config, 1, {});
  CHECK(second.goal_object == "obj2");
  CHECK(second.movable_obstacles.empty());
  SegmanPlanner segman;
  const PlanningOutcome outcome = segman.solve(second, 1, Deadline(test::kTestDeadlineS));
  CHECK(outcome.status != PlanningOutcome::Status::Solved);
  // With obj1 movable it can be solved again (it is then moved off its goal).
  const Scene movable = placement_scene(scene, config, 1, {0});
  CHECK(movable.movable_obstacles == std::vector<std::string>{"obj1"});
}

TEST_CASE("goal objects: a single-object scene is planned exactly as by the planner",
          "[planner][multi]") {
  const Scene scene = test::task("corner");
  SegmanPlanner a, b;
  const PlanningOutcome direct = a.solve(scene, 3, Deadline(test::kTestDeadlineS));
  SequenceReport report;
  const PlanningOutcome sequenced = plan_goal_objects(b, scene, 3, Deadline(test::kTestDeadlineS), &report);
  REQUIRE(direct.status == PlanningOutcome::Status::Solved);
  REQUIRE(sequenced.status == PlanningOutcome::Status::Solved);
  CHECK(plan_to_json(direct.plan) == plan_to_json(sequenced.plan));
  CHECK(report.placements.empty());  // not sequenced at all
}
