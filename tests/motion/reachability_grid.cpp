// The reachability grid that screens Bi-RRT queries: components of the agent's free space.
#include "motion/reachability_grid.hpp"
#include "motion_scenes.hpp"

#include <catch2/catch.hpp>

using namespace segman;

TEST_CASE("a wall across the arena splits the agent's free space in two") {
  Scene scene = test::empty_arena();  // agent r = 0.2, obj at (1.5, -1.5)
  scene.walls.push_back(test::wall_box("split", 0.0, 0.0, 0.1, 4.1));
  const World world(scene);
  const ReachabilityGrid grid(world, 0, 0.02);
  CHECK(grid.components() == 2);
  CHECK_FALSE(grid.may_connect(Vec2(-1.0, 0.0), Vec2(1.0, 0.5)));
  CHECK(grid.may_connect(Vec2(-1.0, 0.0), Vec2(-1.5, 1.5)));
  // Inside the wall there is no free cell: the grid cannot tell, the Bi-RRT will.
  CHECK(grid.may_connect(Vec2(0.0, 0.0), Vec2(1.0, 0.5)));
}

TEST_CASE("a gap wider than the agent joins the two sides") {
  Scene scene = test::empty_arena();
  // Wall from y = -2 to 0.25 and from 0.75 to 2: a 0.5 m gap for a 0.4 m agent.
  scene.walls.push_back(test::wall_box("lower", 0.0, -0.875, 0.1, 2.25));
  scene.walls.push_back(test::wall_box("upper", 0.0, 1.375, 0.1, 1.25));
  const World world(scene);
  const ReachabilityGrid grid(world, 0, 0.02);
  CHECK(grid.components() == 1);
  CHECK(grid.may_connect(Vec2(-1.0, 0.0), Vec2(1.0, 0.5)));
}

TEST_CASE("a passable body does not split the free space") {
  Scene scene = test::empty_arena();
  scene.bodies.push_back(test::box_body("door", 0.0, 0.0, 0.1, 4.1));
  const World world(scene);
  CHECK_FALSE(ReachabilityGrid(world, 0, 0.02).may_connect(Vec2(-1.0, 0.0), Vec2(1.0, 0.0)));
  CHECK(ReachabilityGrid(world, body_bit(1), 0.02).may_connect(Vec2(-1.0, 0.0), Vec2(1.0, 0.0)));
}

TEST_CASE("Maze Hard's goal room is reachable for the agent, through its 4 cm free band") {
  const Scene scene = test::maze_hard();
  const World world(scene);
  const ReachabilityGrid grid(world, 0, 0.02);
  CHECK(grid.may_connect(scene.agent.position, Vec2(-1.5, 1.5)));
}

TEST_CASE("the grid rejects a non-positive cell") {
  const Scene scene = test::empty_arena();
  const World world(scene);
  CHECK_THROWS_AS(ReachabilityGrid(world, 0, 0.0), std::invalid_argument);
}
