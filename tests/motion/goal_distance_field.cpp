// The free-space distance field of a body's origin to a target, against hand-computed lengths.
#include "motion/goal_distance_field.hpp"
#include "motion_scenes.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

using namespace segman;

namespace {
constexpr double kInfinity = std::numeric_limits<double>::infinity();
}  // namespace

// Cell centres lie at -2.04 + 0.02 k, so every point below with two decimals of even hundredths
// is one. The body is obj (0.3 x 0.3), free with its origin within 1.8 of the arena's centre.

TEST_CASE("in the empty arena the field is the 8-connected grid metric, within 8.3 % of Euclid") {
  const Scene scene = test::empty_arena();
  const World world(scene);
  const GoalDistanceField field(world, 0, 0, Vec2(-1.0, 0.0), 0.02);
  CHECK(field.distance(Vec2(-1.0, 0.0)) == Approx(0.0).margin(1e-12));
  // Along an axis: 100 steps of one cell, exact.
  CHECK(field.distance(Vec2(1.0, 0.0)) == Approx(2.0).epsilon(1e-12));
  // 100 cells along x and 40 along y: 60 axis steps and 40 diagonal ones,
  // 60 x 0.02 + 40 x 0.02 sqrt(2) = 2.3314, against hypot(2, 0.8) = 2.1541: +8.2 %.
  const double skewed = field.distance(Vec2(1.0, 0.8));
  CHECK(skewed == Approx(1.2 + 0.8 * std::sqrt(2.0)).epsilon(1e-12));
  CHECK(skewed <= 1.0824 * std::hypot(2.0, 0.8));
  // Between cell centres: the best of the 9 cells around, 1.98 + |(0.025, 0.003)| = 2.00518,
  // closer to the Euclidean 2.005 than the own cell's 2 + |(0.005, 0.003)| = 2.00583.
  CHECK(field.distance(Vec2(1.005, 0.003)) == Approx(1.98 + std::hypot(0.025, 0.003)));

  // Along the diagonal: 100 diagonal steps, exact.
  const GoalDistanceField diagonal(world, 0, 0, Vec2(-1.0, -1.0), 0.02);
  CHECK(diagonal.distance(Vec2(1.0, 1.0)) == Approx(2.0 * std::sqrt(2.0)).epsilon(1e-12));
  // Where obj does not fit (against the back wall) and outside the arena: no distance.
  CHECK(diagonal.distance(Vec2(1.9, 0.0)) == kInfinity);
  CHECK(diagonal.distance(Vec2(5.0, 0.0)) == kInfinity);
}

TEST_CASE("a wall between the body and the target makes the field the detour through the gap") {
  Scene scene = test::empty_arena();
  // The wall along x = 0 with a 0.5 m gap at y in [0.25, 0.75]: obj's origin passes it with
  // y in [0.4, 0.6] over x in [-0.2, 0.2] (0.05 wall half-thickness + 0.15 body half-side).
  scene.walls.push_back(test::wall_box("lower", 0.0, -0.875, 0.1, 2.25));
  scene.walls.push_back(test::wall_box("upper", 0.0, 1.375, 0.1, 1.25));
  const World world(scene);
  const GoalDistanceField field(world, 0, 0, Vec2(-1.0, -0.4), 0.02);
  // From (1, -0.4): diagonally to the gap's corner (0.2, 0.4), 0.8 sqrt(2), along the gap to
  // (-0.2, 0.4), 0.4, and diagonally down to the target, 0.8 sqrt(2): 2.6627 (the straight line
  // is 2). All three legs are grid directions, so the grid metric is exact up to a cell or two
  // where the grid meets the gap's rounded corners.
  const double detour = 2.0 * 0.8 * std::sqrt(2.0) + 0.4;
  CHECK(field.distance(Vec2(1.0, -0.4)) == Approx(detour).margin(0.06));
  // On the target's side the wall is no obstacle: the straight diagonal, exact.
  CHECK(field.distance(Vec2(-0.5, 0.1)) == Approx(0.5 * std::sqrt(2.0)).epsilon(1e-12));
}

TEST_CASE("a target walled off from p leaves p at infinity") {
  // A 0.6 m room around the origin (inner faces at +-0.3): obj fits with |x|, |y| <= 0.15.
  const Scene scene = test::walled_in_agent();
  const World world(scene);
  const GoalDistanceField field(world, 0, 0, Vec2::Zero(), 0.02);
  CHECK(field.distance(Vec2(0.1, 0.0)) == Approx(0.1).epsilon(1e-12));
  CHECK(field.distance(Vec2(1.0, 1.0)) == kInfinity);
  CHECK(field.distance(Vec2(0.35, 0.0)) == kInfinity);  // in the room's wall
  // A target inside a wall: no free cell around it to start from, nothing is reachable.
  const GoalDistanceField in_wall(world, 0, 0, Vec2(0.35, 0.0), 0.02);
  CHECK(in_wall.distance(Vec2(0.1, 0.0)) == kInfinity);
  CHECK(in_wall.distance(Vec2(1.0, 1.0)) == kInfinity);
}

TEST_CASE("a target whose own cell is blocked is reached from a free neighbouring cell") {
  Scene scene = test::empty_arena();
  // A block with its left face at x = 0.515: obj's origin is free for x <= 0.365 at y = 0, so the
  // cell centred at 0.38 holding the target (0.375, 0) is blocked, the one at 0.36 free.
  scene.walls.push_back(test::wall_box("block", 1.0, 0.0, 0.97, 0.4));
  const World world(scene);
  const GoalDistanceField field(world, 0, 0, Vec2(0.375, 0.0), 0.02);
  // At the target itself: the free cell's 0.015 and back, an overestimate of twice the way to
  // the nearest free cell centre.
  CHECK(field.distance(Vec2(0.375, 0.0)) == Approx(0.03).epsilon(1e-9));
  // Seeded at 0.015 at x = 0.36, then 43 cells to x = -0.5.
  CHECK(field.distance(Vec2(-0.5, 0.0)) == Approx(0.875).epsilon(1e-12));
}

TEST_CASE("the field treats bodies in `ignore` as absent and others as obstacles") {
  Scene scene = test::empty_arena();
  scene.bodies.push_back(test::box_body("door", 0.0, 0.0, 0.1, 4.1));  // across the arena
  const World world(scene);
  const GoalDistanceField blocked(world, 0, 0, Vec2(-1.0, 0.0), 0.02);
  CHECK(blocked.distance(Vec2(1.0, 0.0)) == kInfinity);
  const GoalDistanceField open(world, 0, body_bit(1), Vec2(-1.0, 0.0), 0.02);
  CHECK(open.distance(Vec2(1.0, 0.0)) == Approx(2.0).epsilon(1e-12));
}

TEST_CASE("Maze Hard: the object's way to its goal room is longer than the straight line") {
  const Scene scene = test::maze_hard();
  const World world(scene);
  const int obj = scene.goal_object_index();
  const GoalDistanceField field(world, obj, 0, scene.goal.center, 0.02);
  const Vec2 start = scene.bodies[obj].position;
  const double d = field.distance(start);
  CHECK(d < kInfinity);  // obj (0.4 x 0.3) fits through the 0.45 m entrance
  CHECK(d > (start - scene.goal.center).norm() + 0.2);
}

TEST_CASE("the field rejects a non-positive cell and an unknown body") {
  const Scene scene = test::empty_arena();
  const World world(scene);
  CHECK_THROWS_AS(GoalDistanceField(world, 0, 0, Vec2::Zero(), 0.0), std::invalid_argument);
  CHECK_THROWS_AS(GoalDistanceField(world, 1, 0, Vec2::Zero(), 0.02), std::invalid_argument);
  CHECK_THROWS_AS(GoalDistanceField(world, -1, 0, Vec2::Zero(), 0.02), std::invalid_argument);
}
