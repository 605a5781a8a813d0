// Signed distance between a disc and a rounded box (World::disc_proximities,
// World::disc_body_distance), against numbers worked out by hand on test::slab():
// a 1.0 x 0.4 box at the origin with corner radius 0.05 (core corners at (+-0.45, +-0.15)).
#include "world_test_support.hpp"
#include "world/world.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

using namespace segman;

namespace {

/// The one proximity of a disc of radius 0.2 at `center` to the slab (the only shape).
Proximity slab_proximity(const World& world, const Vec2& center, double radius = 0.2) {
  std::vector<Proximity> found;
  world.disc_proximities(center, radius, 0, 10.0, found);
  REQUIRE(found.size() == 1);
  return found.front();
}

/// The hand formula: signed distance from p to the slab's rounded box, minus the disc radius.
double slab_distance(const Vec2& p, double radius) {
  const Vec2 core_half(0.45, 0.15);
  const Vec2 q = p.cwiseAbs() - core_half;
  const double outside = q.cwiseMax(0.0).norm();
  const double inside = std::min(q.maxCoeff(), 0.0);
  return outside + inside - 0.05 - radius;
}

}  // namespace

TEST_CASE("disc facing a face of a rounded box: distance to the flat side", "[world][disc]") {
  Scene scene = test::empty_scene();
  scene.walls.push_back(test::slab());
  const World world(scene);

  // Above the top face: 0.6 - 0.2 (half height, corners included) - 0.2 (disc) = 0.2.
  const Proximity above = slab_proximity(world, Vec2(0.0, 0.6));
  CHECK(above.distance == Approx(0.2).margin(test::kExact));
  test::check_near(above.normal, Vec2(0.0, 1.0));
  test::check_near(above.point_on_other, Vec2(0.0, 0.2));
  test::check_near(above.point_on_query, Vec2(0.0, 0.4));
  CHECK(above.other.kind == ShapeRef::Kind::Wall);
  CHECK(above.other.index == 0);

  // Right of the right face: 0.9 - 0.5 - 0.2 = 0.2, normal +x.
  const Proximity right = slab_proximity(world, Vec2(0.9, -0.1));
  CHECK(right.distance == Approx(0.2).margin(test::kExact));
  test::check_near(right.normal, Vec2(1.0, 0.0));
}

TEST_CASE("disc facing a rounded corner: |p - core corner| - r - R", "[world][disc]") {
  Scene scene = test::empty_scene();
  scene.walls.push_back(test::slab());
  const World world(scene);

  // p = core corner (0.45, 0.15) + (0.3, 0.4): |p - corner| = 0.5, so 0.5 - 0.05 - 0.2 = 0.25
  // (a sharp box would give |p - (0.5, 0.2)| - 0.2 = 0.230). Normal (0.6, 0.8).
  const Proximity corner = slab_proximity(world, Vec2(0.75, 0.55));
  CHECK(corner.distance == Approx(0.25).margin(test::kExact));
  test::check_near(corner.normal, Vec2(0.6, 0.8));
  test::check_near(corner.point_on_other, Vec2(0.45 + 0.05 * 0.6, 0.15 + 0.05 * 0.8));
  test::check_near(corner.point_on_query, Vec2(0.75 - 0.2 * 0.6, 0.55 - 0.2 * 0.8));

  // Lower-left corner, by symmetry.
  const Proximity mirrored = slab_proximity(world, Vec2(-0.75, -0.55));
  CHECK(mirrored.distance == Approx(0.25).margin(test::kExact));
  test::check_near(mirrored.normal, Vec2(-0.6, -0.8));
}

TEST_CASE("overlapping disc: penetration depth and the direction that separates", "[world][disc]") {
  Scene scene = test::empty_scene();
  scene.walls.push_back(test::slab());
  const World world(scene);

  SECTION("through the top face: 0.35 - 0.2 - 0.2 = -0.05") {
    const Proximity p = slab_proximity(world, Vec2(0.1, 0.35));
    CHECK(p.distance == Approx(-0.05).margin(test::kExact));
    test::check_near(p.normal, Vec2(0.0, 1.0));
    test::check_near(p.point_on_other, Vec2(0.1, 0.2));   // on the slab's surface
    test::check_near(p.point_on_query, Vec2(0.1, 0.15));  // the disc's deepest point
  }
  SECTION("into the rounded corner: |(0.12, 0.16)| - 0.25 = -0.05") {
    const Proximity p = slab_proximity(world, Vec2(0.57, 0.31));
    CHECK(p.distance == Approx(-0.05).margin(test::kExact));
    test::check_near(p.normal, Vec2(0.6, 0.8));
  }
  SECTION("centre inside the core: nearest face (top, 0.1 away) + r + R = -0.35") {
    const Proximity p = slab_proximity(world, Vec2(0.3, 0.05));
    CHECK(p.distance == Approx(-0.35).margin(test::kExact));
    test::check_near(p.normal, Vec2(0.0, 1.0));
  }
}

TEST_CASE("disc signed distance is continuous across 0 and its gradient is the normal", "[world][disc]") {
  Scene scene = test::empty_scene();
  scene.walls.push_back(test::slab());
  const World world(scene);
  const double h = 1e-4;

  // Sample around the slab, outside and inside, face and corner regions, including points whose
  // distance is within 1e-5 of 0 on both sides.
  std::vector<Vec2> samples;
  for (double angle = 0.05; angle < 2.0 * M_PI; angle += 0.3) {
    for (double ring : {0.1, 0.2, 0.25, 0.25 + 1e-5, 0.25 - 1e-5, 0.3, 0.6}) {
      samples.emplace_back(0.45 * std::cos(angle) + ring * std::cos(angle), 0.15 * std::sin(angle) + ring * std::sin(angle));
    }
  }
  for (const Vec2& p : samples) {
    // Inside the core rectangle the distance has kinks (its medial axis): keep clear of it.
    if ((p.cwiseAbs() - Vec2(0.45, 0.15)).maxCoeff() < 0.01) continue;
    CAPTURE(p.x(), p.y());
    const Proximity here = slab_proximity(world, p);
    CHECK(here.distance == Approx(slab_distance(p, 0.2)).margin(test::kExact));
    CHECK(here.normal.norm() == Approx(1.0).margin(test::kExact));
    const Vec2 gradient((slab_proximity(world, p + h * Vec2::UnitX()).distance -
                         slab_proximity(world, p - h * Vec2::UnitX()).distance) / (2 * h),
                        (slab_proximity(world, p + h * Vec2::UnitY()).distance -
                         slab_proximity(world, p - h * Vec2::UnitY()).distance) / (2 * h));
    CHECK((gradient - here.normal).norm() < 1e-2);
  }
}

TEST_CASE("disc_proximities: margin selects shapes, results are appended", "[world][disc]") {
  Scene scene = test::empty_scene();
  scene.walls.push_back(test::slab());
  scene.walls.push_back(test::named_box("post", Vec2(1.5, 0.0), Vec2(0.2, 0.2)));  // sharp, r = 0
  const World world(scene);

  // Disc of 0.2 at (1.0, 0.0): slab gap 1.0 - 0.5 - 0.2 = 0.3, post gap 1.5 - 0.1 - 1.0 - 0.2 = 0.2.
  std::vector<Proximity> found(1);  // a stale entry: must be kept
  world.disc_proximities(Vec2(1.0, 0.0), 0.2, 0, 0.25, found);
  REQUIRE(found.size() == 2);
  CHECK(found[1].other.index == 1);
  CHECK(found[1].distance == Approx(0.2).margin(test::kExact));
  test::check_near(found[1].normal, Vec2(-1.0, 0.0));

  found.clear();
  world.disc_proximities(Vec2(1.0, 0.0), 0.2, 0, 0.2 - 1e-4, found);  // the post is just outside
  CHECK(found.empty());

  world.disc_proximities(Vec2(1.0, 0.0), 0.2, 0, 0.0, found);  // margin 0: only contacts
  CHECK(found.empty());
  world.disc_proximities(Vec2(1.2001, 0.0), 0.2, 0, 0.0, found);  // 0.1 mm into the post
  REQUIRE(found.size() == 1);
  CHECK(found[0].distance == Approx(-1e-4).margin(test::kExact));
}

TEST_CASE("disc_body_distance: closest part at any distance", "[world][disc]") {
  Scene scene = test::empty_scene();
  // A compound body at (1, 1): parts 0.2 x 0.2 at offsets (0, 0) and (0.5, 0).
  scene.bodies.push_back(test::body("lock", Vec2(1.0, 1.0),
                                    {test::named_box("lock", Vec2::Zero(), Vec2(0.2, 0.2)),
                                     test::named_box("lock_s1", Vec2(0.5, 0.0), Vec2(0.2, 0.2), 0.05)}));
  const World world(scene);

  // Far away, right of the second part (centre (1.5, 1)): 3.0 - 1.5 - 0.1 - 0.2 = 1.2.
  const Proximity far = world.disc_body_distance(Vec2(3.0, 1.0), 0.2, 0);
  CHECK(far.distance == Approx(1.2).margin(test::kExact));
  CHECK(far.other.part == 1);
  test::check_near(far.normal, Vec2(1.0, 0.0));

  // Touching the first part from below: 1.0 - 0.1 - 0.2 = 0.7 -> distance 0 (a grasp).
  const Proximity touch = world.disc_body_distance(Vec2(1.0, 0.7), 0.2, 0);
  CHECK(touch.distance == Approx(0.0).margin(test::kExact));
  CHECK(touch.other.part == 0);
  test::check_near(touch.point_on_other, Vec2(1.0, 0.9));
}
