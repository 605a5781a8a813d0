// Merging pick-and-places (planner/pick_and_place_merging.hpp) on hand-made plans whose merged
// form is worked out by hand: the object pushed along the bottom wall into the corner, then
// pulled up along the right wall, in two pick-and-places with different grasps.
#include "manipulation_plan/validator.hpp"
#include "planner/pick_and_place_merging.hpp"
#include "planner_test_support.hpp"
#include "world/world.hpp"

#include <catch2/catch.hpp>

#include <random>

using namespace segman;

namespace {

Segment transit(std::vector<Vec2> path) {
  Segment s;
  s.agent_path = std::move(path);
  return s;
}

Segment transfer(const Vec2& offset, std::vector<Vec2> path) {
  Segment s;
  s.kind = Segment::Kind::Transfer;
  s.object = "obj";
  s.offset = offset;
  s.agent_path = std::move(path);
  return s;
}

/// Corner's arena (inner faces at +-1.95) with the object (0.30 m square) at (1.0, -1.8) on the
/// bottom wall, the agent (r 0.2) at the origin and the goal at (1.8, -1.0), by the right wall.
/// `with_block`: a block at x 1.0..1.3, y -1.3..-0.8, over the corner of the L.
Scene l_scene(bool with_block) {
  Scene scene = test::task("corner");
  scene.bodies[0].position = Vec2(1.0, -1.8);
  scene.goal.center = Vec2(1.8, -1.0);
  if (with_block)
    scene.walls.push_back(NamedBox{"block", RoundedBox{Vec2(1.15, -1.05), Vec2(0.3, 0.5), 0.0}});
  return scene;
}

/// Push right from the left (grasp offset (0.35, -0.05): the agent clear of the bottom wall) into
/// the corner, go round to the top of the object, pull it up (offset (0.05, -0.35)).
Plan l_plan(const Scene& scene) {
  Plan plan;
  plan.task = scene.task;
  plan.segments = {
      transit({{0.0, 0.0}, {0.65, -1.75}}),
      transfer({0.35, -0.05}, {{0.65, -1.75}, {1.45, -1.75}}),
      transit({{1.45, -1.75}, {1.45, -1.45}, {1.75, -1.45}}),
      transfer({0.05, -0.35}, {{1.75, -1.45}, {1.75, -0.65}}),
  };
  return plan;
}

MergeCounts merged(const Scene& scene, Plan& plan) {
  World world(scene);
  std::mt19937_64 rng(1);
  return merge_pick_and_places(scene, world, plan, SegmanParameters{}, rng, Deadline(60.0));
}

}  // namespace

TEST_CASE("merging: two pick-and-places of the object in the open become one carry",
          "[planner][merging]") {
  const Scene scene = l_scene(false);
  Plan plan = l_plan(scene);
  REQUIRE(validate_plan(scene, plan).valid);
  const MergeCounts counts = merged(scene, plan);
  CHECK(counts.attempts == 1);
  CHECK(counts.merged == 1);
  // The first grasp held along the object's whole L: (1.0, -1.8) -> (1.8, -1.8) -> (1.8, -1.0),
  // the agent 0.35 m left of it and 0.05 m higher. The old reach stays; the plan ends there.
  REQUIRE(plan.segments.size() == 2);
  CHECK(plan.segments[0].agent_path == l_plan(scene).segments[0].agent_path);
  const Segment& carry = plan.segments[1];
  CHECK(carry.kind == Segment::Kind::Transfer);
  CHECK(carry.offset == Vec2(0.35, -0.05));
  REQUIRE(carry.agent_path.size() == 3);
  CHECK((carry.agent_path[0] - Vec2(0.65, -1.75)).norm() < 1e-12);
  CHECK((carry.agent_path[1] - Vec2(1.45, -1.75)).norm() < 1e-12);
  CHECK((carry.agent_path[2] - Vec2(1.45, -0.95)).norm() < 1e-12);
  const ValidationResult check = validate_plan(scene, plan);
  INFO(check.summary);
  CHECK(check.valid);
  CHECK(check.pnp_count == 1);
}

TEST_CASE("merging: a turn the agent cannot follow with either grasp stays two pick-and-places",
          "[planner][merging]") {
  // The block stands 0.15 m from where each grasp would put the agent on the other leg of the L:
  // left of the object on the way up (x 1.45 against the block's face at 1.3), above it on the
  // way right (y -1.45 against its underside at -1.3).
  const Scene scene = l_scene(true);
  Plan plan = l_plan(scene);
  REQUIRE(validate_plan(scene, plan).valid);
  const Plan before = plan;
  const MergeCounts counts = merged(scene, plan);
  CHECK(counts.attempts == 1);
  CHECK(counts.merged == 0);
  REQUIRE(plan.segments.size() == before.segments.size());
  for (std::size_t k = 0; k < plan.segments.size(); ++k)
    CHECK(plan.segments[k].agent_path == before.segments[k].agent_path);
}

TEST_CASE("merging: configurations along a plan", "[planner][merging]") {
  const Scene scene = l_scene(false);
  const std::vector<Configuration> along = configurations_along(scene, l_plan(scene));
  REQUIRE(along.size() == 5);
  CHECK(along[0].agent == Vec2(0.0, 0.0));
  CHECK((along[2].bodies[0] - Vec2(1.8, -1.8)).norm() < 1e-12);
  CHECK((along[4].bodies[0] - Vec2(1.8, -1.0)).norm() < 1e-12);
  CHECK(along[4].agent == Vec2(1.75, -0.65));
}
