// Several goal objects in one scene (planner/multi_object/): the precedence measured on a
// hand-built scene, the order it forces, and every planner placing both objects there with a plan
// the validator accepts; a single-object scene planned exactly as by the planner itself.
#include "planner/baselines/hmap_planner.hpp"
#include "planner/multi_object/goal_object_sequence.hpp"
#include "planner/segman_planner.hpp"
#include "manipulation_plan/plan_json.hpp"
#include "planner_test_support.hpp"
#include "time_breakdown/time_breakdown.hpp"
#include "scene/scene_json.hpp"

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
    // obj2 first, obj1 last. SeGMan (seed 1, since the Bi-RRT keeps 1 mm of clearance) moves
    // obj2 off its goal while placing obj1, chooses the order anew and places them again: each
    // reorder adds one placement.
    REQUIRE(report.placements.size() == 2 + static_cast<std::size_t>(report.reorders));
    CHECK(report.placements.front().object == "obj2");
    CHECK(report.placements.back().object == "obj1");
    CHECK(report.reorders <= 2);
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

namespace {

/// What the stand-in planners below do to "place" the scene's goal object: one transfer straight
/// onto its goal, a Solved outcome.
void place_straight(const Scene& scene, PlanningOutcome& outcome) {
  const Vec2 from = scene.bodies[scene.goal_object_index()].position;
  outcome.plan.append({Segment::Kind::Transfer, scene.goal_object, Vec2::Zero(), {from, scene.goal.center}});
  outcome.status = PlanningOutcome::Status::Solved;
}

/// A stand-in planner for the sequencing logic alone: it "places" the scene's goal object with one
/// transfer straight onto its goal, and, when it is asked to place obj1 while obj2 is movable, it
/// first carries obj2 1 m off its goal (and fails when obj2 is not movable). The plans are not
/// meant to be valid motions; only where they leave the bodies matters.
class DisplacingPlanner final : public Planner {
 public:
  std::string name() const override { return "displacing"; }
  PlanningOutcome solve(const Scene& scene, std::uint64_t, const Deadline&) override {
    calls.push_back(scene.goal_object);
    PlanningOutcome outcome;
    const bool obj2_movable = std::find(scene.movable_obstacles.begin(), scene.movable_obstacles.end(),
                                        "obj2") != scene.movable_obstacles.end();
    if (scene.goal_object == "obj1") {
      if (!obj2_movable) {
        outcome.status = PlanningOutcome::Status::Failed;
        outcome.reason = "obj2 in the way";
        return outcome;
      }
      const Vec2 from = scene.bodies[scene.body_index("obj2")].position;
      outcome.plan.append({Segment::Kind::Transfer, "obj2", Vec2::Zero(), {from, from + Vec2(1.0, 0.0)}});
    }
    place_straight(scene, outcome);
    return outcome;
  }
  std::vector<std::string> calls;
};

}  // namespace

TEST_CASE("goal objects: a placed object moved off its goal is placed again, the rest re-ordered",
          "[planner][multi]") {
  const Scene scene = two_goals_corridor();  // order: obj2, then obj1
  DisplacingPlanner planner;
  SequenceReport report;
  const PlanningOutcome outcome = plan_goal_objects(planner, scene, 1, Deadline(10.0), &report);
  INFO(outcome.reason);
  REQUIRE(outcome.status == PlanningOutcome::Status::Solved);
  // obj2 placed; obj1 fails with obj2 fixed, succeeds moving it; obj2 placed again.
  CHECK(planner.calls == std::vector<std::string>{"obj2", "obj1", "obj1", "obj2"});
  REQUIRE(report.placements.size() == 3);
  CHECK(report.placements[0].object == "obj2");
  CHECK_FALSE(report.placements[0].placed_objects_movable);
  CHECK(report.placements[1].object == "obj1");
  CHECK(report.placements[1].placed_objects_movable);
  CHECK(report.placements[2].object == "obj2");
  CHECK(report.reorders == 1);
  // Both end at their goals.
  const Configuration end = configurations_along(scene, outcome.plan).back();
  for (const ObjectGoal& g : scene.object_goals())
    CHECK((end.bodies[scene.body_index(g.object)] - g.goal.center).norm() < 1e-12);
}

TEST_CASE("goal objects: a placement that keeps failing ends the run with its reason",
          "[planner][multi]") {
  const Scene scene = two_goals_corridor();
  // A planner that never finds a plan: the run fails at the first object in the order (obj2),
  // with the planner's reason prefixed by the object.
  class FailingForObj2 final : public Planner {
   public:
    std::string name() const override { return "fails"; }
    PlanningOutcome solve(const Scene& scene, std::uint64_t, const Deadline&) override {
      PlanningOutcome outcome;
      outcome.status = PlanningOutcome::Status::Failed;
      outcome.reason = "no plan for " + scene.goal_object;
      return outcome;
    }
  } planner;
  const PlanningOutcome outcome = plan_goal_objects(planner, scene, 1, Deadline(10.0));
  CHECK(outcome.status == PlanningOutcome::Status::Failed);
  CHECK(outcome.reason == "goal object 'obj2': no plan for obj2");
}

namespace {

/// A stand-in planner for the search over orders: it places the goal object with one transfer
/// straight onto its goal (as DisplacingPlanner), but fails when `blocks` says so for the bodies
/// where the placement scene has them.
class ConditionalPlanner final : public Planner {
 public:
  using Blocks = std::function<bool(const Scene&)>;
  explicit ConditionalPlanner(Blocks blocks) : blocks_(std::move(blocks)) {}
  std::string name() const override { return "conditional"; }
  PlanningOutcome solve(const Scene& scene, std::uint64_t, const Deadline&) override {
    calls.push_back(scene.goal_object);
    PlanningOutcome outcome;
    if (blocks_(scene)) {
      outcome.status = PlanningOutcome::Status::Failed;
      outcome.reason = "blocked";
      return outcome;
    }
    place_straight(scene, outcome);
    return outcome;
  }
  std::vector<std::string> calls;

 private:
  Blocks blocks_;
};

bool at_its_goal(const Scene& placement, const Scene& scene, const std::string& object) {
  for (const ObjectGoal& g : scene.object_goals())
    if (g.object == object)
      return (placement.bodies[placement.body_index(object)].position - g.goal.center).norm() < 1e-9;
  return false;
}

}  // namespace

TEST_CASE("goal objects: an object that fails from a state is tried after the others",
          "[planner][multi]") {
  // The order puts obj2 first, but (as when obj1 is parked on obj2's way) obj2 can be placed
  // only once obj1 is at its goal: obj2 fails, obj1 is placed, then obj2.
  const Scene scene = two_goals_corridor();
  ConditionalPlanner planner([&](const Scene& placement) {
    return placement.goal_object == "obj2" && !at_its_goal(placement, scene, "obj1");
  });
  SequenceReport report;
  const PlanningOutcome outcome = plan_goal_objects(planner, scene, 1, Deadline(10.0), &report);
  INFO(outcome.reason);
  REQUIRE(outcome.status == PlanningOutcome::Status::Solved);
  CHECK(planner.calls == std::vector<std::string>{"obj2", "obj1", "obj2"});
  REQUIRE(outcome.plan.segments.size() == 2);
  CHECK(outcome.plan.segments[0].object == "obj1");
  CHECK(outcome.plan.segments[1].object == "obj2");
  // Without the search over orders, the first failure ends the run.
  ConditionalPlanner again([&](const Scene& placement) {
    return placement.goal_object == "obj2" && !at_its_goal(placement, scene, "obj1");
  });
  MultiObjectParameters no_backtracking;
  no_backtracking.backtrack = false;
  const PlanningOutcome kept = plan_goal_objects(again, scene, 1, Deadline(10.0), nullptr, &no_backtracking);
  CHECK(kept.status == PlanningOutcome::Status::Failed);
  CHECK(kept.reason == "goal object 'obj2': blocked");
}

TEST_CASE("goal objects: a placement after which every other object fails is undone",
          "[planner][multi]") {
  // obj2 (first in the order) can be placed, but with obj2 at its goal obj1 cannot, fixed or
  // movable: obj2's placement is undone, obj1 goes first, then obj2 again.
  const Scene scene = two_goals_corridor();
  ConditionalPlanner planner([&](const Scene& placement) {
    return placement.goal_object == "obj1" && at_its_goal(placement, scene, "obj2");
  });
  SequenceReport report;
  const PlanningOutcome outcome = plan_goal_objects(planner, scene, 1, Deadline(10.0), &report);
  INFO(outcome.reason);
  REQUIRE(outcome.status == PlanningOutcome::Status::Solved);
  // obj1 is tried with obj2 fixed, then with it movable, before the placement is undone.
  CHECK(planner.calls == std::vector<std::string>{"obj2", "obj1", "obj1", "obj1", "obj2"});
  // The undone placement left nothing in the plan.
  REQUIRE(outcome.plan.segments.size() == 2);
  CHECK(outcome.plan.segments[0].object == "obj1");
  CHECK(outcome.plan.segments[1].object == "obj2");
  CHECK(report.reorders == 1);
  const Configuration end = configurations_along(scene, outcome.plan).back();
  for (const ObjectGoal& g : scene.object_goals())
    CHECK((end.bodies[scene.body_index(g.object)] - g.goal.center).norm() < 1e-12);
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

TEST_CASE("goal objects: the agent left against obj2 at its goal still reaches obj1",
          "[planner][multi]") {
  // two-goals-corridor just after obj2's placement, as SeGMan left it at seeds 11 and 16 of the
  // two-object scene: the agent 0.5 mm into obj2 at goal2 and 2.5 mm from block_s, wedged for the
  // Bi-RRT's grown check (motion/bi_rrt.hpp), and obj2 a movable obstacle. Before contact exits,
  // obj1's pick plan found no path from there, and obj1 was placed only by moving obj2 away (3
  // PnPs at seeds 1-3 instead of 2).
  const Scene scene =
      load_scene(std::string(SEGMAN_TEST_DATA_DIR) + "/scene/two-goals-corridor-wedged.json");
  for (const std::uint64_t seed : {1u, 2u, 3u}) {
    SegmanPlanner segman;
    reset_time_breakdown();
    const PlanningOutcome outcome = segman.solve(scene, seed, Deadline(test::kTestDeadlineS));
    INFO("seed " << seed << ": " << outcome.reason);
    REQUIRE(outcome.status == PlanningOutcome::Status::Solved);
    CHECK(validate_plan(scene, outcome.plan).valid);
    CHECK(time_breakdown().contact_exits >= 1);
    for (const Segment& segment : outcome.plan.segments) CHECK(segment.object != "obj2");
  }
}
