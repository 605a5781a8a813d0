// World::is_stable / release_motion: one Box2D step of a dynamic copy (docs/design.md: "after a release,
// nothing overlaps, so a Box2D step with the objects dynamic moves nothing by more than 1 mm").
#include "world_test_support.hpp"
#include "world/stability_step.hpp"
#include "world/world.hpp"

#include <catch2/catch.hpp>

using namespace segman;

namespace {

/// test::shelf_scene() with a second box "b" touching "obj" from the right and the agent
/// (radius 0.2) touching "b" from the right.
Scene resting_scene() {
  Scene scene = test::shelf_scene();
  scene.bodies.push_back(test::body("b", Vec2(0.3, 0.25), {test::named_box("b", Vec2::Zero(), Vec2(0.3, 0.3), 0.02)}));
  scene.agent.position = Vec2(0.65, 0.25);
  return scene;
}

}  // namespace

TEST_CASE("touching bodies are stable", "[world][stability]") {
  const World world(resting_scene());
  const Configuration config = world.scene().initial_configuration();
  CHECK(world.release_motion(config) < 1e-6);
  CHECK(world.is_stable(config));
}

TEST_CASE("overlapping bodies are not stable, and the step does not touch the world", "[world][stability]") {
  World world(resting_scene());
  Configuration config = world.scene().initial_configuration();

  SECTION("two boxes 2 cm into each other") {
    config.bodies[1].x() -= 0.02;
    CHECK_FALSE(world.is_stable(config));
  }
  SECTION("a box 2 cm into the wall") {
    config.bodies[0].y() -= 0.02;
    CHECK_FALSE(world.is_stable(config));
  }
  SECTION("the agent 2 cm into a box") {
    config.agent.x() -= 0.02;
    CHECK_FALSE(world.is_stable(config));
  }
  CHECK(world.body_position(0) == Vec2(0.0, 0.25));
  CHECK(world.body_position(1) == Vec2(0.3, 0.25));
}

TEST_CASE("detection threshold of the one-step test", "[world][stability]") {
  // The numbers documented in WorldParameters::stability_length_scale: a 1 mm overlap with the
  // wall is pushed by < 1 mm (passes), a 3 mm one by more; between two boxes each moves half.
  const World world(resting_scene());
  Configuration config = world.scene().initial_configuration();
  config.agent = Vec2(1.5, 1.5);  // out of the way
  config.bodies[1] = Vec2(-1.5, 1.5);

  Configuration into_wall = config;
  into_wall.bodies[0].y() -= 0.001;
  CHECK(world.release_motion(into_wall) < 1e-3);
  into_wall.bodies[0].y() -= 0.002;
  CHECK(world.release_motion(into_wall) > 1e-3);

  Configuration pair = world.scene().initial_configuration();
  pair.agent = Vec2(1.5, 1.5);
  pair.bodies[0].y() += 0.5;  // off the shelf
  pair.bodies[1] = pair.bodies[0] + Vec2(0.3 - 0.003, 0.0);
  const double pair_motion = world.release_motion(pair);
  CHECK(pair_motion > 0.5e-3);
  CHECK(pair_motion < 1e-3);
  pair.bodies[1].x() -= 0.002;
  CHECK(world.release_motion(pair) > 1e-3);
}

TEST_CASE("the step builds only the walls near a body, with the same result", "[world][stability]") {
  // Far walls cannot touch a body in one step (stability_wall_margin): 500 of them, 1 m away, do
  // not change the push of a box 3 mm into the shelf, nor are they needed for it.
  Scene scene = resting_scene();
  for (int i = 0; i < 500; ++i)
    scene.walls.push_back(test::named_box("far" + std::to_string(i), Vec2(1.5, -1.5), Vec2(0.1, 0.1), 0.0));
  const World world(scene);
  Configuration config = world.scene().initial_configuration();
  config.agent = Vec2(1.5, 1.5);
  config.bodies[0].y() -= 0.003;
  std::vector<int> every_wall(scene.walls.size());
  for (std::size_t i = 0; i < every_wall.size(); ++i) every_wall[i] = static_cast<int>(i);
  const double with_all = largest_release_motion(scene, config, world.parameters(), every_wall);
  CHECK(with_all > 1e-3);
  CHECK(world.release_motion(config) == with_all);
  CHECK(largest_release_motion(scene, config, world.parameters(), {0}) == with_all);  // the shelf
}
