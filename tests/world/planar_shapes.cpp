// Signed distances to turned boxes, convex polygons and discs (scene format 4), against numbers
// worked out by hand. Every shape is convex and nothing rotates, so each distance is that of a
// disc or polygon translated against another: closed forms below, one per section.
#include "world_test_support.hpp"
#include "scene/scene_json.hpp"
#include "world/scene_check.hpp"
#include "world/world.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <vector>

using namespace segman;

namespace {

const double kPi = std::acos(-1.0);
const double kRoot2 = std::sqrt(2.0);

/// A sharp 0.4 x 0.4 square wall at the origin turned by 45 degrees: a diamond with vertices at
/// (+-0.2 sqrt 2, 0) and (0, +-0.2 sqrt 2), faces 0.2 from its centre along (+-1, +-1)/sqrt 2.
NamedBox diamond() { return NamedBox{"diamond", RoundedBox{Vec2::Zero(), Vec2(0.4, 0.4), 0.0, kPi / 4}}; }

/// A right triangle wall with skin 0.01 at (1, 0): core vertices (1, 0), (1.4, 0), (1, 0.4),
/// hypotenuse on the line x + y = 1.4.
NamedBox triangle(double angle = 0.0) {
  return NamedBox{"triangle", RoundedBox{Vec2(1.0, 0.0), Vec2::Zero(), 0.01, angle, ShapeKind::Polygon,
                                         {Vec2(0.0, 0.0), Vec2(0.4, 0.0), Vec2(0.0, 0.4)}}};
}

/// A disc wall of radius 0.15 at (-1, 0).
NamedBox pillar() { return NamedBox{"pillar", make_disc(Vec2(-1.0, 0.0), 0.15)}; }

Scene planar_scene() {
  Scene scene = test::empty_scene();
  scene.walls = {diamond(), triangle(), pillar()};
  return scene;
}

/// The one proximity of a disc of radius 0.1 at `center` within 0.5 m.
Proximity disc_proximity(const World& world, const Vec2& center) {
  std::vector<Proximity> found;
  world.disc_proximities(center, 0.1, 0, 0.5, found);
  REQUIRE(found.size() == 1);
  return found.front();
}

/// The one proximity of body 0 at `position` within 0.5 m.
Proximity body_proximity(const World& world, const Vec2& position) {
  std::vector<Proximity> found;
  world.body_proximities(0, position, 0, 0.5, found);
  REQUIRE(found.size() == 1);
  return found.front();
}

}  // namespace

TEST_CASE("shape bounds and core vertices of turned shapes", "[world][planar]") {
  const Bounds d = shape_bounds(diamond().box);
  test::check_near(d.lower, Vec2(-0.2 * kRoot2, -0.2 * kRoot2));
  test::check_near(d.upper, Vec2(0.2 * kRoot2, 0.2 * kRoot2));
  const Bounds t = shape_bounds(triangle(kPi / 2).box);  // turned: (1, 0), (1, 0.4), (0.6, 0)
  test::check_near(t.lower, Vec2(0.59, -0.01));
  test::check_near(t.upper, Vec2(1.01, 0.41));
  CHECK(is_axis_aligned(pillar().box));
  CHECK_FALSE(is_axis_aligned(diamond().box));
  CHECK_FALSE(is_axis_aligned(triangle().box));
}

TEST_CASE("a disc against a turned box: vertex, face, penetration", "[world][planar]") {
  Scene scene = test::empty_scene();
  scene.walls = {diamond()};
  const World world(scene);
  SECTION("above the top vertex: 0.5 - 0.2 sqrt 2 - 0.1") {
    const Proximity p = disc_proximity(world, Vec2(0.0, 0.5));
    CHECK(p.distance == Approx(0.4 - 0.2 * kRoot2).margin(test::kExact));
    test::check_near(p.normal, Vec2(0.0, 1.0));
    test::check_near(p.point_on_other, Vec2(0.0, 0.2 * kRoot2));
  }
  SECTION("off the face: 0.3 sqrt 2 - 0.2 - 0.1") {
    const Proximity p = disc_proximity(world, Vec2(0.3, 0.3));
    CHECK(p.distance == Approx(0.3 * kRoot2 - 0.3).margin(test::kExact));
    test::check_near(p.normal, Vec2(1.0, 1.0) / kRoot2);
  }
  SECTION("centre just outside the vertex: 0.3 - 0.2 sqrt 2 - 0.1 < 0") {
    const Proximity p = disc_proximity(world, Vec2(0.0, 0.3));
    CHECK(p.distance == Approx(0.2 - 0.2 * kRoot2).margin(test::kExact));
    CHECK(world.disc_collides(Vec2(0.0, 0.3), 0.1));
  }
  SECTION("centre inside the core: the face 0.2 - 0.05 sqrt 2 away, minus 0.1") {
    const Proximity p = disc_proximity(world, Vec2(0.05, 0.05));
    CHECK(p.distance == Approx(-(0.2 - 0.05 * kRoot2) - 0.1).margin(test::kExact));
    test::check_near(p.normal, Vec2(1.0, 1.0) / kRoot2);
  }
  SECTION("the unturned square would be 0.09 away where the diamond is 0.01 deep") {
    CHECK(world.disc_collides(Vec2(0.0, 0.37), 0.1));  // 0.37 - 0.2 sqrt 2 - 0.1 = -0.0128
    CHECK_FALSE(world.disc_collides(Vec2(0.0, 0.39), 0.1));  // +0.0072
  }
}

TEST_CASE("a disc against a convex polygon with skin, turned and not", "[world][planar]") {
  Scene scene = test::empty_scene();
  SECTION("off the hypotenuse: 0.4 / sqrt 2 - 0.01 - 0.1") {
    scene.walls = {triangle()};
    const World world(scene);
    const Proximity p = disc_proximity(world, Vec2(1.4, 0.4));
    CHECK(p.distance == Approx(0.4 / kRoot2 - 0.11).margin(test::kExact));
    test::check_near(p.normal, Vec2(1.0, 1.0) / kRoot2);
    test::check_near(p.point_on_other, Vec2(1.2, 0.2) + 0.01 * Vec2(1.0, 1.0) / kRoot2);
  }
  SECTION("the triangle turned by 90 degrees, the disc turned with it: the same distance") {
    scene.walls = {triangle(kPi / 2)};
    const World world(scene);
    const Proximity p = disc_proximity(world, Vec2(0.6, 0.4));
    CHECK(p.distance == Approx(0.4 / kRoot2 - 0.11).margin(test::kExact));
    test::check_near(p.normal, Vec2(-1.0, 1.0) / kRoot2);
  }
  SECTION("centre inside the core, 0.05 above the bottom edge: -0.05 - 0.01 - 0.1") {
    scene.walls = {triangle()};
    const World world(scene);
    const Proximity p = disc_proximity(world, Vec2(1.1, 0.05));
    CHECK(p.distance == Approx(-0.16).margin(test::kExact));
    test::check_near(p.normal, Vec2(0.0, -1.0));
  }
}

TEST_CASE("discs against discs and boxes against discs", "[world][planar]") {
  Scene scene = test::empty_scene();
  scene.walls = {pillar()};
  SECTION("agent disc vs disc wall: centre distance - 0.15 - 0.1") {
    const World world(scene);
    CHECK(disc_proximity(world, Vec2(-1.0, 0.5)).distance == Approx(0.25).margin(test::kExact));
    const Proximity p = disc_proximity(world, Vec2(-1.3, -0.4));
    CHECK(p.distance == Approx(0.25).margin(test::kExact));
    test::check_near(p.normal, Vec2(-0.6, -0.8));
    test::check_near(p.point_on_other, Vec2(-1.0, 0.0) + 0.15 * Vec2(-0.6, -0.8));
    CHECK(disc_proximity(world, Vec2(-1.0, 0.2)).distance == Approx(-0.05).margin(test::kExact));
    CHECK(world.disc_collides(Vec2(-1.0, 0.2), 0.1));
    CHECK_FALSE(world.disc_collides(Vec2(-1.0, 0.26), 0.1));
  }
  scene.bodies.push_back(test::body("box", Vec2(1.5, 1.5), {test::named_box("box", Vec2::Zero(), Vec2(0.2, 0.2))}));
  const World world(scene);
  SECTION("box body above the disc: face 0.3 above the centre, minus 0.15") {
    const Proximity p = body_proximity(world, Vec2(-1.0, 0.4));
    CHECK(p.distance == Approx(0.15).margin(test::kExact));
    test::check_near(p.normal, Vec2(0.0, 1.0));
  }
  SECTION("box corner (-0.8, 0.2) off the disc: 0.2 sqrt 2 - 0.15") {
    const Proximity p = body_proximity(world, Vec2(-0.7, 0.3));
    CHECK(p.distance == Approx(0.2 * kRoot2 - 0.15).margin(test::kExact));
    test::check_near(p.normal, Vec2(1.0, 1.0) / kRoot2);
  }
  SECTION("disc centre outside the core, 0.1 below its face: 0.1 - 0.15") {
    CHECK(body_proximity(world, Vec2(-1.0, 0.2)).distance == Approx(-0.05).margin(test::kExact));
  }
  SECTION("disc centre inside the core, 0.05 above its bottom face: -0.05 - 0.15") {
    const Proximity p = body_proximity(world, Vec2(-1.0, 0.05));
    CHECK(p.distance == Approx(-0.2).margin(test::kExact));
    test::check_near(p.normal, Vec2(0.0, 1.0));
    CHECK(world.body_collides(0, Vec2(-1.0, 0.05)));
  }
}

TEST_CASE("bodies with disc and polygon parts against turned walls", "[world][planar]") {
  Scene scene = test::empty_scene();
  scene.walls = {diamond()};
  // A disc part of radius 0.1 offset (0.1, 0) from its body, and a triangle part.
  scene.bodies.push_back(test::body("puck", Vec2(1.5, 1.5), {NamedBox{"puck", make_disc(Vec2(0.1, 0.0), 0.1)}}));
  scene.bodies.push_back(test::body(
      "wedge", Vec2(-1.5, 1.5),
      {NamedBox{"wedge", RoundedBox{Vec2::Zero(), Vec2::Zero(), 0.0, 0.0, ShapeKind::Polygon,
                                    {Vec2(-0.1, 0.0), Vec2(0.1, 0.0), Vec2(0.0, 0.1)}}}}));
  const World world(scene);
  SECTION("disc part above the diamond's top vertex") {
    const Proximity p = body_proximity(world, Vec2(-0.1, 0.5));  // disc centre (0, 0.5)
    CHECK(p.distance == Approx(0.4 - 0.2 * kRoot2).margin(test::kExact));
    test::check_near(p.point_on_query, Vec2(0.0, 0.4));
  }
  SECTION("the wedge's bottom edge on the diamond's top vertex: touching, then 0.01 deep") {
    std::vector<Proximity> found;
    world.body_proximities(1, Vec2(0.0, 0.2 * kRoot2 + 0.05), 0, 0.5, found);
    REQUIRE(found.size() == 1);
    CHECK(found[0].distance == Approx(0.05).margin(test::kExact));
    CHECK(world.body_collides(1, Vec2(0.0, 0.2 * kRoot2 - 0.01)));
    CHECK_FALSE(world.body_collides(1, Vec2(0.0, 0.2 * kRoot2 + 0.001)));
  }
  SECTION("deep in the diamond, sharp against sharp: found with a tolerance too") {
    // The wedge's centre on the diamond's: both cores overlap, GJK's core distance is 0, and a
    // check with a tolerance (a negative margin) must still see the overlap (it once dropped it,
    // as if 0 - the skins, here 0, were a distance).
    const Vec2 centre(0.0, 0.0);
    CHECK(world.body_collides(1, centre, 0, 0.0));
    CHECK(world.body_collides(1, centre, 0, 0.001));
    std::vector<Proximity> found;
    world.body_proximities(1, centre, 0, -0.001, found);
    REQUIRE(found.size() == 1);
    CHECK(found[0].distance < -0.1);
  }
  SECTION("the wedge's upper edge parallel to the diamond's lower-left face") {
    // The wedge at (-0.4, -0.4): vertices (-0.5, -0.4), (-0.3, -0.4), (-0.4, -0.3); its edge from
    // (-0.3, -0.4) to (-0.4, -0.3) lies on x + y = -0.7, the face on x + y = -0.2 sqrt 2.
    std::vector<Proximity> found;
    world.body_proximities(1, Vec2(-0.4, -0.4), 0, 0.5, found);
    REQUIRE(found.size() == 1);
    CHECK(found[0].distance == Approx((0.7 - 0.2 * kRoot2) / kRoot2).margin(test::kExact));
    test::check_near(found[0].normal, Vec2(-1.0, -1.0) / kRoot2);
  }
}

TEST_CASE("the hand-built planar scenes load with a collision-free start", "[world][planar]") {
  // tests/data/planar: a 45-degree corridor, a turned block across a doorway, a triangular goal
  // object, a forest of disc pillars.
  int scenes = 0;
  for (const auto& entry : std::filesystem::directory_iterator(SEGMAN_TEST_DATA_DIR "/planar")) {
    INFO(entry.path());
    const Scene scene = load_scene(entry.path());
    CHECK_NOTHROW(check_initial_state(scene, entry.path().string()));
    ++scenes;
  }
  CHECK(scenes == 4);
}

TEST_CASE("the turned block closes the doorway, the diagonal corridor holds the turned object",
          "[world][planar]") {
  {
    // The doorway is |y| < 0.3 at x = 0; the 0.5 x 0.15 block turned by 30 degrees spans
    // |y| <= 0.25 sin 30 + 0.075 cos 30 = 0.190, leaving 0.11 m each side for a 0.4 m disc.
    const World world(load_scene(SEGMAN_TEST_DATA_DIR "/planar/turned-door.json"));
    for (double y = -0.3; y <= 0.3; y += 0.01) CHECK(world.disc_collides(Vec2(0.0, y), 0.2));
    CHECK_FALSE(world.disc_collides(Vec2(0.0, 0.0), 0.2, body_bit(1)));  // once the block is gone
  }
  {
    // The corridor's walls are 0.4 from its centre line: the object turned with it (half width
    // 0.15) fits anywhere along it; the same object unturned (half diagonal 0.2121 across) too,
    // but the agent beside it (0.2 + 0.15 + 0.2 = 0.55 across) does not: it must follow behind.
    const Scene scene = load_scene(SEGMAN_TEST_DATA_DIR "/planar/diagonal-corridor.json");
    const World world(scene);
    const int obj = scene.goal_object_index();
    for (double t = -1.2; t <= 1.2; t += 0.1) CHECK_FALSE(world.body_collides(obj, Vec2(t, t)));
    // The agent 0.25 off the centre line reaches 0.45, 0.05 into the wall; 0.2 off it touches.
    CHECK(world.disc_collides(0.25 * Vec2(1.0, -1.0) / std::sqrt(2.0), 0.2));
    CHECK_FALSE(world.disc_collides(0.199 * Vec2(1.0, -1.0) / std::sqrt(2.0), 0.2));
  }
}
