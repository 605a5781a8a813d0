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

TEST_CASE("one wall raster serves the grids of every configuration of the bodies") {
  Scene scene = test::empty_arena();  // agent r = 0.2, obj at (1.5, -1.5)
  scene.walls.push_back(test::wall_box("split", 0.0, -1.0, 0.1, 2.1));  // y -2.05 .. 0.05
  scene.bodies.push_back(test::box_body("door", 0.0, 1.0, 0.1, 1.9));   // y 0.05 .. 1.95
  World world(scene);
  const double cell = 0.02;
  const AgentWallRaster walls(world, cell);
  // Brute force: the disc at every cell centre, as the grid's definition says.
  const auto free_cells_by_hand = [&](BodyMask passable) {
    long free = 0;
    const Vec2 origin = scene.arena_min;
    const Vec2 extent = scene.arena_max - origin;
    for (int j = 0; j < static_cast<int>(extent.y() / cell); ++j)
      for (int i = 0; i < static_cast<int>(extent.x() / cell); ++i)
        free += !world.disc_collides(origin + cell * Vec2(i + 0.5, j + 0.5), scene.agent.radius,
                                     passable);
    return free;
  };
  const Vec2 left(-1.0, 0.0), right(1.0, 0.0);
  // The door closes the way past the wall's top end: two components.
  ReachabilityGrid closed(world, 0, walls);
  CHECK(closed.free_cells() == free_cells_by_hand(0));
  CHECK_FALSE(closed.may_connect(left, right));
  // Slid right by 1 m it leaves the agent a 0.9 m strip beside the wall to get down past it.
  world.set_body_position(1, Vec2(1.0, 1.0));
  const ReachabilityGrid open(world, 0, walls);
  CHECK(open.free_cells() == free_cells_by_hand(0));
  CHECK(open.may_connect(left, right));
  CHECK(open.components() == ReachabilityGrid(world, 0, cell).components());
  // Passable, the door is no obstacle wherever it is; the goal object stays one.
  world.set_body_position(1, Vec2(0.0, 1.0));
  const ReachabilityGrid passable(world, body_bit(1), walls);
  CHECK(passable.free_cells() == free_cells_by_hand(body_bit(1)));
  CHECK(passable.may_connect(left, right));
  CHECK(passable.free_cells() < free_cells_by_hand(body_bit(0) | body_bit(1)));
}

TEST_CASE("a body placed anywhere: the windowed links agree with the whole flood",
          "[reachability][regrasp_route]") {
  // A door body moved along a corridor 0.5 m wide: where it plugs the corridor, the agent's two
  // sides of it are apart; elsewhere they are joined (within the window or round the walls).
  Scene scene = test::empty_arena();  // agent r = 0.2
  scene.walls.push_back(test::wall_box("below", 0.0, -0.55, 4.1, 0.6));
  scene.walls.push_back(test::wall_box("above", -0.275, 0.55, 3.55, 0.6));  // open at x > 1.5
  scene.bodies.push_back(test::box_body("door", -1.0, 0.0, 0.2, 0.4));
  const World world(scene);
  const int door = scene.body_index("door");
  const BodyPlaceReachability reach(world, door, 0.025);
  const std::vector<Vec2> offsets{Vec2(-0.3, 0.0), Vec2(0.3, 0.0)};
  for (double x = -1.5; x <= 1.8; x += 0.1) {
    const Vec2 place(x, 0.0);
    std::vector<Vec2> points;
    for (const Vec2& o : offsets) points.push_back(place + o);
    const std::vector<std::uint32_t> links = reach.links_with_body_at(place, points);
    const ReachabilityGrid whole = reach.with_body_at(place);
    INFO("door at x = " << x);
    CHECK(((links[0] & 2u) != 0) == whole.may_connect(points[0], points[1]));
  }
  // Plugging the corridor far from its open end: the two sides are apart.
  const Vec2 plug(-1.0, 0.0);
  CHECK_FALSE(reach.with_body_at(plug).may_connect(plug + offsets[0], plug + offsets[1]));
  CHECK((reach.links_with_body_at(plug, {plug + offsets[0], plug + offsets[1]})[0] & 2u) == 0);
}
