// The pick problem on Corner: the grasp nearest the initial guess, restarts from random states,
// and the touch/no-penetration verdict.
#include "optimization/clearance.hpp"
#include "optimization/grasp.hpp"
#include "optimization/pick.hpp"
#include "optimization_scenes.hpp"
#include "scene/input_error.hpp"
#include "world/world.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

using namespace segman;

namespace {

void require_grasp(const World& world, const PickResult& result) {
  INFO(result.reason);
  REQUIRE(result.feasible);
  const double radius = world.scene().agent.radius;
  CHECK(std::abs(world.disc_body_distance(result.grasp, radius, result.body).distance) <= 1e-3);
  CHECK(std::abs(result.touch_distance) <= 1e-3);
  // Penetrates nothing: no wall, and not the object either (beyond the touch tolerance).
  CHECK_FALSE(world.disc_collides(result.grasp, radius, 0, 1e-3));
  CHECK(result.offset == world.body_position(result.body) - result.grasp);
}

}  // namespace

TEST_CASE("pick finds the grasp on the face nearest the guess", "[optimization][pick]") {
  const KomoParameters params = test::with_solver(SEGMAN_EACH_SOLVER);
  const Scene scene = test::corner();
  const World world(scene);
  const int obj = scene.goal_object_index();
  // Guess left of the object: the nearest touching position is on the left face's normal,
  // x = 1.6 - 0.15 - 0.2 = 1.25 (the cost |x - guess|^2 is minimal there).
  const PickResult left = solve_pick(world, obj, Vec2(0.9, -1.6), params);
  require_grasp(world, left);
  CHECK(left.grasp.x() == Approx(1.25).margin(1e-4));
  CHECK(left.grasp.y() == Approx(-1.6).margin(1e-4));
  CHECK(left.offset.x() == Approx(0.35).margin(1e-4));
  // Guess above: y = -1.6 + 0.35 = -1.25.
  const PickResult above = solve_pick(world, obj, Vec2(1.55, -0.8), params);
  require_grasp(world, above);
  CHECK(above.grasp.x() == Approx(1.55).margin(1e-4));
  CHECK(above.grasp.y() == Approx(-1.25).margin(1e-4));
}

TEST_CASE("pick from a guess in the wall gap slides to a free face", "[optimization][pick]") {
  const KomoParameters params = test::with_solver(SEGMAN_EACH_SOLVER);
  const Scene scene = test::corner();
  const World world(scene);
  const int obj = scene.goal_object_index();
  // Right of the object the gap to the wall is 0.2 m < the agent's 0.4 m diameter: the touch
  // point nearest the guess is inside the wall, so the solution must leave that face.
  std::mt19937_64 rng(3);
  const PickResult result = solve_pick(world, PickProblem{obj, Vec2(1.85, -1.6)}, rng,
                                       params);
  require_grasp(world, result);
  CHECK(result.tries >= 1);
  CHECK(result.tries <= params.pick_tries);
  CHECK((result.grasp.x() <= 1.25 + 1e-3 || result.grasp.y() >= -1.25 - 1e-3));
}

TEST_CASE("pick with restarts is deterministic for a seed", "[optimization][pick]") {
  const KomoParameters params = test::with_solver(SEGMAN_EACH_SOLVER);
  const Scene scene = test::corner();
  const World world(scene);
  const PickProblem problem{scene.goal_object_index(), Vec2(1.9, -1.9)};
  std::mt19937_64 a(11);
  std::mt19937_64 b(11);
  const PickResult first = solve_pick(world, problem, a, params);
  const PickResult second = solve_pick(world, problem, b, params);
  CHECK(first.feasible == second.feasible);
  CHECK(first.grasp == second.grasp);
  CHECK(first.tries == second.tries);
}

TEST_CASE("grasp candidates of the Corner object are on its two free faces", "[optimization][pick]") {
  const Scene scene = test::corner();
  const World world(scene);
  const std::vector<Vec2> candidates =
      grasp_candidates(world, scene.goal_object_index(), 0.2, Vec2(0.0, 0.0), 5e-4);
  // The 0.3 m object at (1.6, -1.6), corner radius 0.02: left (1.25, -1.6) and top (1.6, -1.25)
  // face midpoints (the right and bottom ones are in the walls), then the ends of the flat part
  // of those faces, 0.15 - 0.02 = 0.13 m along them; last the point nearest the agent at the
  // origin, the top-left corner's touch point.
  REQUIRE(candidates.size() == 7u);
  CHECK((candidates[0] - Vec2(1.25, -1.6)).norm() < 1e-9);
  CHECK((candidates[1] - Vec2(1.6, -1.25)).norm() < 1e-9);
  CHECK((candidates[2] - Vec2(1.25, -1.73)).norm() < 1e-9);
  CHECK((candidates[3] - Vec2(1.47, -1.25)).norm() < 1e-9);
  CHECK((candidates[4] - Vec2(1.25, -1.47)).norm() < 1e-9);
  CHECK((candidates[5] - Vec2(1.73, -1.25)).norm() < 1e-9);
  const Vec2 corner_centre(1.6 - 0.13, -1.6 + 0.13);  // centre of the rounded corner's arc
  CHECK((candidates[6] - corner_centre).norm() == Approx(0.22).margin(1e-6));
  for (const Vec2& grasp : candidates)
    CHECK(std::abs(world.disc_body_distance(grasp, 0.2, 0).distance) < 1e-6);
}

TEST_CASE("a free side contact slides along a side whose middle grazes a wall",
          "[optimization][pick]") {
  // Corner's object (0.3 m at (1.6, -1.6)), the agent r = 0.2. A ledge under the left side
  // (top at y = -1.75) takes 0.05 m off the disc at the side's middle (1.25, -1.6): the free
  // place is 0.05 m up the side, the second step of r / 8 = 0.025 m, where the disc touches the
  // ledge. The right side faces the outer wall at x = 1.95 along its whole length.
  Scene scene = test::corner();
  scene.walls.push_back(NamedBox{"ledge", RoundedBox{Vec2(1.15, -1.85), Vec2(0.5, 0.2), 0.0}});
  const World world(scene);
  const BodyBounds bounds = body_bounds(world, scene.goal_object_index());
  CHECK(world.disc_collides(side_middle(bounds, 0, -1.0, 0.2), 0.2, 0, 5e-4));
  const std::optional<Vec2> left = free_side_contact(world, bounds, 0, -1.0, 0.2, 0, 5e-4);
  REQUIRE(left);
  CHECK((*left - Vec2(1.25, -1.55)).norm() < 1e-9);
  CHECK_FALSE(free_side_contact(world, bounds, 0, 1.0, 0.2, 0, 5e-4));
  // Without the ledge the middle is free and is the answer.
  const World open(test::corner());
  CHECK((*free_side_contact(open, bounds, 0, -1.0, 0.2, 0, 5e-4) - Vec2(1.25, -1.6)).norm() < 1e-9);
}

TEST_CASE("a turned body is bounded in its own frame, its side middles on its faces",
          "[optimization][pick][planar]") {
  // Corner's object, 0.3 m square at (1.6, -1.6), as one box 0.4 x 0.2 turned by 30 degrees.
  Scene scene = test::corner();
  Body& object = scene.bodies[scene.goal_object_index()];
  const double a = std::numbers::pi / 6;
  object.parts = {NamedBox{"core", RoundedBox{Vec2::Zero(), Vec2(0.4, 0.2), 0.01, a}}};
  const Vec2 centre = World(scene).body_position(scene.goal_object_index());
  const Vec2 along(std::cos(a), std::sin(a)), across(-std::sin(a), std::cos(a));
  SECTION("one turned box: the frame is its own, the bound the box itself") {
    const World world(scene);
    const BodyBounds frame = body_frame_bounds(world, scene.goal_object_index());
    CHECK((frame.center - centre).norm() < 1e-12);
    CHECK(frame.half_size.x() == Approx(0.2).margin(1e-12));
    CHECK(frame.half_size.y() == Approx(0.1).margin(1e-12));
    CHECK((frame.axis(0) - along).norm() < 1e-12);
    // The push grasp behind the long side: on the face's normal, the radius off the face.
    CHECK((side_middle(frame, 0, -1.0, 0.2) - (centre - 0.4 * along)).norm() < 1e-12);
    CHECK((side_middle(frame, 1, 1.0, 0.2) - (centre + 0.3 * across)).norm() < 1e-12);
    CHECK(std::abs(world.disc_body_distance(side_middle(frame, 1, 1.0, 0.2), 0.2,
                                            scene.goal_object_index()).distance) < 1e-9);
    // The world-axis bound of the same box is larger: its core's half extents (0.19, 0.09)
    // turned, plus the 1 cm skin: 0.19 cos30 + 0.09 sin30 + 0.01 = 0.2195.
    CHECK(body_bounds(world, scene.goal_object_index()).half_size.x() ==
          Approx(0.19 * std::cos(a) + 0.09 * std::sin(a) + 0.01).margin(1e-12));
  }
  SECTION("a second part a quarter turn on shares the frame (30 and 120 degrees are one frame)") {
    object.parts.push_back(NamedBox{"arm", RoundedBox{0.3 * along, Vec2(0.2, 0.1), 0.0,
                                                      a + std::numbers::pi / 2}});
    const World world(scene);
    const BodyBounds frame = body_frame_bounds(world, scene.goal_object_index());
    CHECK((frame.axis(0) - along).norm() < 1e-12);
    // Along the frame's x: from -0.2 (the core) to 0.3 + 0.05 (the arm, 0.1 wide that way).
    CHECK(frame.half_size.x() == Approx(0.275).margin(1e-12));
    CHECK((frame.center - (centre + 0.075 * along)).norm() < 1e-12);
  }
  SECTION("parts at angles that differ modulo a quarter turn: the world's axes") {
    object.parts.push_back(NamedBox{"arm", RoundedBox{0.3 * along, Vec2(0.2, 0.1), 0.0, 0.1}});
    const World world(scene);
    const BodyBounds frame = body_frame_bounds(world, scene.goal_object_index());
    const BodyBounds aabb = body_bounds(world, scene.goal_object_index());
    CHECK(frame.axes == Eigen::Matrix2d::Identity());
    CHECK(frame.center == aabb.center);
    CHECK(frame.half_size == aabb.half_size);
  }
}

TEST_CASE("a grasp a hair from a wall slides along its face to keep the wall clearance",
          "[optimization][pick][clearance]") {
  // Corner's object (0.3 m at (1.6, -1.6)), the agent r = 0.2. A post whose left face is at
  // x = 1.8003 beside the top side: the disc at the top side's middle (1.6, -1.25) is 0.3 mm from
  // it. Keeping 1 mm takes 0.7 mm to the left along the flat face (the slide's 1 um extra on top),
  // still touching the object.
  Scene scene = test::corner();
  scene.walls.push_back(NamedBox{"post", RoundedBox{Vec2(1.8503, -1.15), Vec2(0.1, 0.3), 0.0}});
  const World world(scene);
  const int object = scene.goal_object_index();
  const Vec2 middle(1.6, -1.25);
  const std::optional<Vec2> slid = slide_off_walls(world, object, 0.2, middle, 1e-3, 5e-4);
  REQUIRE(slid);
  CHECK(slid->x() == Approx(1.6 - 7e-4 - 1e-6).margin(1e-9));
  CHECK(slid->y() == Approx(-1.25).margin(1e-9));
  CHECK(std::abs(world.disc_body_distance(*slid, 0.2, object).distance) < 1e-9);
  CHECK(keeps_wall_clearance(world, MovingShape::agent(0.2), *slid, 1e-3));
  // A grasp that keeps the clearance already is its own answer.
  CHECK((*slide_off_walls(world, object, 0.2, Vec2(1.25, -1.6), 1e-3, 5e-4) - Vec2(1.25, -1.6)).norm() < 1e-12);
  // The candidates carry the slid grasp in the middle's place.
  const std::vector<Vec2> candidates = grasp_candidates(world, object, 0.2, Vec2(0.0, 0.0), 5e-4, 1e-3);
  REQUIRE(candidates.size() >= 2u);
  CHECK((candidates[1] - *slid).norm() < 1e-9);
  // A wall across the face (0.3 mm above the disc on the top side) leaves no slide.
  Scene lid = test::corner();
  lid.walls.push_back(NamedBox{"lid", RoundedBox{Vec2(1.6, -0.9997), Vec2(0.4, 0.1), 0.0}});
  const World covered(lid);
  CHECK_FALSE(slide_off_walls(covered, object, 0.2, middle, 1e-3, 5e-4));
}

TEST_CASE("pick rejects an unknown body", "[optimization][pick]") {
  const Scene scene = test::corner();
  const World world(scene);
  CHECK_THROWS_AS(solve_pick(world, 3, Vec2::Zero(), KomoParameters{}), InputError);
}
