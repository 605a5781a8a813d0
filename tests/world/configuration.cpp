// Moving bodies, compound bodies, ignore masks: what the planners change between queries.
#include "world_test_support.hpp"
#include "world/world.hpp"

#include <catch2/catch.hpp>

#include <stdexcept>
#include <string>
#include <vector>

using namespace segman;

namespace {

/// Lock-like: a compound body "lock" (root box 0.2 x 0.2 at the origin of the body, a child box
/// 0.2 x 0.2 at offset (0.5, 0)), and a plain box "obj" 0.3 x 0.3 at (-1, 0). No walls.
Scene compound_scene() {
  Scene scene = test::empty_scene();
  scene.bodies.push_back(test::body("lock", Vec2(1.0, 1.0),
                                    {test::named_box("lock", Vec2::Zero(), Vec2(0.2, 0.2)),
                                     test::named_box("lock_s1", Vec2(0.5, 0.0), Vec2(0.2, 0.2))}));
  scene.bodies.push_back(test::body("obj", Vec2(-1.0, 0.0), {test::named_box("obj", Vec2::Zero(), Vec2(0.3, 0.3), 0.02)}));
  return scene;
}

}  // namespace

TEST_CASE("a compound body moves as one", "[world][configuration]") {
  World world(compound_scene());
  const Vec2 on_child_before(1.5, 1.0);  // centre of the child part at the initial position
  const Vec2 on_child_after(1.5, 0.0);
  CHECK(world.disc_collides(on_child_before, 0.05));
  CHECK_FALSE(world.disc_collides(on_child_after, 0.05));

  world.set_body_position(0, Vec2(1.0, 0.0));
  CHECK(world.body_position(0) == Vec2(1.0, 0.0));
  CHECK_FALSE(world.disc_collides(on_child_before, 0.05));
  CHECK(world.disc_collides(on_child_after, 0.05));
  CHECK(world.disc_collides(Vec2(1.0, 0.0), 0.05));  // the root part came along

  // The child at its new place: a disc of 0.1 at (1.5, 0.4) is 0.4 - 0.1 - 0.1 = 0.2 away.
  const Proximity to_child = world.disc_body_distance(Vec2(1.5, 0.4), 0.1, 0);
  CHECK(to_child.distance == Approx(0.2).margin(1e-6));
  CHECK(to_child.other.part == 1);
}

TEST_CASE("set_configuration and configuration round-trip", "[world][configuration]") {
  World world(compound_scene());
  const Configuration initial = world.configuration(Vec2(0.5, 0.5));
  CHECK(initial.agent == Vec2(0.5, 0.5));
  REQUIRE(initial.bodies.size() == 2);
  CHECK(initial.bodies[1] == Vec2(-1.0, 0.0));

  Configuration moved = initial;
  moved.bodies[0] = Vec2(-1.0, -1.0);
  moved.bodies[1] = Vec2(1.0, -1.0);
  world.set_configuration(moved);
  CHECK(world.body_position(0) == Vec2(-1.0, -1.0));
  CHECK(world.body_position(1) == Vec2(1.0, -1.0));
  CHECK(world.disc_collides(Vec2(1.0, -1.0), 0.05));
  CHECK_FALSE(world.disc_collides(Vec2(-1.0, 0.0), 0.05));

  moved.bodies.pop_back();
  CHECK_THROWS_AS(world.set_configuration(moved), std::invalid_argument);
}

TEST_CASE("many moves keep the world consistent", "[world][configuration]") {
  // The broad phase re-inserts moved fixtures; after thousands of moves queries must still see
  // every body exactly where it was put last.
  World world(compound_scene());
  for (int i = 0; i < 5000; ++i) world.set_body_position(1, Vec2(-1.5 + 0.0006 * i, 0.3 * (i % 7) - 0.9));
  const Vec2 last = world.body_position(1);
  CHECK(world.disc_collides(last, 0.01));
  CHECK(world.disc_body_distance(last + Vec2(0.0, 0.5), 0.1, 1).distance == Approx(0.5 - 0.15 - 0.1).margin(1e-6));
}

TEST_CASE("ignore masks exclude bodies, never walls", "[world][configuration]") {
  Scene scene = compound_scene();
  scene.walls.push_back(test::named_box("wall", Vec2(-1.0, 0.3), Vec2(1.0, 0.1)));  // just above obj
  World world(scene);

  // A disc covering obj (body 1) and the wall.
  const Vec2 center(-1.0, 0.2);
  CHECK(world.disc_collides(center, 0.1));
  CHECK(world.disc_collides(center, 0.1, body_bit(1)));  // the wall still collides
  std::vector<Proximity> found;
  world.disc_proximities(center, 0.1, body_bit(1), 0.0, found);
  REQUIRE(found.size() == 1);
  CHECK(found[0].other.kind == ShapeRef::Kind::Wall);

  // Only obj: ignoring it frees the disc; ignoring another body does not.
  const Vec2 below(-1.0, -0.1);
  CHECK(world.disc_collides(below, 0.1));
  CHECK(world.disc_collides(below, 0.1, body_bit(0)));
  CHECK_FALSE(world.disc_collides(below, 0.1, body_bit(1)));
  CHECK_FALSE(world.disc_collides(below, 0.1, body_bit(0) | body_bit(1)));

  // A body query never hits the body itself, and honours the mask for the others.
  CHECK_FALSE(world.body_collides(1, Vec2(-1.0, -0.2)));        // overlaps its own old place only
  CHECK(world.body_collides(0, Vec2(-1.0, -0.1)));              // lock root onto obj
  CHECK_FALSE(world.body_collides(0, Vec2(-1.0, -0.1), body_bit(1)));
}

TEST_CASE("body_proximities reports each (part, shape) pair", "[world][configuration]") {
  Scene scene = compound_scene();
  scene.walls.push_back(test::named_box("floor", Vec2(1.25, 0.5), Vec2(1.0, 0.1)));  // top at y = 0.55
  World world(scene);
  // Lock at (1, 0.75): both parts' bottoms at 0.65, 0.1 above the floor.
  std::vector<Proximity> found;
  world.body_proximities(0, Vec2(1.0, 0.75), 0, 0.2, found);
  REQUIRE(found.size() == 2);
  for (const Proximity& p : found) {
    CHECK(p.other.kind == ShapeRef::Kind::Wall);
    CHECK(p.distance == Approx(0.1).margin(1e-6));
    CHECK(p.normal.y() == Approx(1.0).margin(1e-6));
    CHECK(p.point_on_query.y() == Approx(0.65).margin(1e-6));
  }
  CHECK(found[0].point_on_query.x() != Approx(found[1].point_on_query.x()).margin(0.1));
}

TEST_CASE("a scene with more bodies than a BodyMask holds is refused", "[world][configuration]") {
  Scene scene = test::empty_scene();
  for (int i = 0; i <= kMaxBodies; ++i) {
    const std::string name = std::to_string(i);  // unique names; the world does not read them
    scene.bodies.push_back(test::body(name, Vec2(-1.9 + 0.05 * i, 1.9), {test::named_box(name, Vec2::Zero(), Vec2(0.01, 0.01))}));
  }
  CHECK_THROWS_AS(World(scene), std::invalid_argument);
  scene.bodies.pop_back();
  CHECK_NOTHROW(World(scene));
}
