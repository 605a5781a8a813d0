// The initial reach guess: straight when it clears the object, else around its grown bounds.
#include "optimization/reach_guess.hpp"
#include "optimization_scenes.hpp"
#include "world/world.hpp"

#include <catch2/catch.hpp>

using namespace segman;

TEST_CASE("a reach that clears the object is the straight segment", "[optimization][reach]") {
  const Scene scene = test::corner();
  const World world(scene);
  const std::vector<Vec2> path =
      reach_path_guess(world, scene.goal_object_index(), 0.2, 0.02, Vec2(1.0, -1.0),
                       Vec2(1.25, -1.6));
  CHECK(path == std::vector<Vec2>{Vec2(1.0, -1.0), Vec2(1.25, -1.6)});
}

TEST_CASE("a regrasp from the left face to the top face goes around the corner",
          "[optimization][reach]") {
  const Scene scene = test::corner();
  const World world(scene);
  // Object bounds [1.45, 1.75] x [-1.75, -1.45], grown by 0.2 + 0.02: [1.23, 1.97]^2 mirrored.
  // From the left face (1.25, -1.6) the shorter way to the top face (1.6, -1.25) is clockwise
  // through the top-left corner (1.23, -1.23).
  const std::vector<Vec2> path = reach_path_guess(world, scene.goal_object_index(), 0.2, 0.02,
                                                  Vec2(1.25, -1.6), Vec2(1.6, -1.25));
  const std::vector<Vec2> expected = {Vec2(1.25, -1.6), Vec2(1.23, -1.6), Vec2(1.23, -1.23),
                                      Vec2(1.6, -1.23), Vec2(1.6, -1.25)};
  REQUIRE(path.size() == expected.size());
  for (std::size_t i = 0; i < path.size(); ++i) {
    INFO("point " << i);
    CHECK((path[i] - expected[i]).norm() < 1e-9);
  }
  // Every point of the detour keeps the agent off the object.
  for (std::size_t i = 1; i + 1 < path.size(); ++i) {
    CHECK(world.disc_body_distance(path[i], 0.2, scene.goal_object_index()).distance > 0.0);
  }
}

TEST_CASE("a regrasp to the opposite face takes the shorter side", "[optimization][reach]") {
  const Scene scene = test::corner();
  const World world(scene);
  // From the top face slightly right of centre to the bottom face slightly right of centre:
  // clockwise via the right corners (x = 1.97) is shorter than via the left ones.
  const std::vector<Vec2> path = reach_path_guess(world, scene.goal_object_index(), 0.2, 0.02,
                                                  Vec2(1.65, -1.25), Vec2(1.65, -1.95));
  REQUIRE(path.size() == 6u);
  CHECK((path[2] - Vec2(1.97, -1.23)).norm() < 1e-9);
  CHECK((path[3] - Vec2(1.97, -1.97)).norm() < 1e-9);
}
