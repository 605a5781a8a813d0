// Scene's own methods, on the hand-written scene tests/data/scene/minimal.json.
#include "scene/scene.hpp"
#include "scene/scene_json.hpp"
#include "scene_test_support.hpp"

#include <catch2/catch.hpp>

using namespace segman;

TEST_CASE("Scene finds bodies by name", "[scene]") {
  const Scene scene = load_scene(test::test_data("scene/minimal.json"));
  CHECK(scene.body_index("obj") == 0);
  CHECK(scene.body_index("obj1") == 1);
  CHECK(scene.body_index("obj1_s1") == -1);  // a part, not a body
  CHECK(scene.body_index("wall_a") == -1);
  CHECK(scene.goal_object_index() == 0);
  CHECK(scene.movable_obstacle_indices() == std::vector<int>{1});
}

TEST_CASE("Scene's initial configuration is the agent and body positions as given", "[scene]") {
  const Scene scene = load_scene(test::test_data("scene/minimal.json"));
  const Configuration config = scene.initial_configuration();
  CHECK(config.agent == Vec2(-0.5, -0.5));
  REQUIRE(config.bodies.size() == 2);
  CHECK(config.bodies[0] == Vec2(0.5, -0.5));
  CHECK(config.bodies[1] == Vec2(-0.5, 0.3));
}

TEST_CASE("part_at places a part of a compound body in the world", "[scene]") {
  const Scene scene = load_scene(test::test_data("scene/minimal.json"));
  const NamedBox& arm = scene.bodies[1].parts[1];  // obj1_s1, offset (0.15, 0.15)
  const RoundedBox placed = part_at(arm, Vec2(0.25, -0.25));
  CHECK(placed.center.isApprox(Vec2(0.4, -0.1), 1e-15));
  CHECK(placed.size == Vec2(0.2, 0.1));
  CHECK(placed.corner_radius == 0.05);
}
