// Signed distance between rounded boxes (World::body_proximities, body_collides, box_collides),
// against numbers worked out by hand on test::slab() (a 1.0 x 0.4 box at the origin, corner
// radius 0.05, core half extents (0.45, 0.15)) and a 0.3 x 0.3 body with corner radius 0.02
// (core half extents (0.13, 0.13)). Their Minkowski difference is a rectangle of half extents
// (0.58, 0.28) rounded by 0.07: distance = signed distance of the centre offset to it - 0.07.
#include "world_test_support.hpp"
#include "world/world.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

using namespace segman;

namespace {

Scene slab_and_block() {
  Scene scene = test::empty_scene();
  scene.walls.push_back(test::slab());
  scene.bodies.push_back(test::body("block", Vec2(1.5, 1.5), {test::named_box("block", Vec2::Zero(), Vec2(0.3, 0.3), 0.02)}));
  return scene;
}

/// The one proximity between the block (at `position`) and the slab.
Proximity block_proximity(const World& world, const Vec2& position) {
  std::vector<Proximity> found;
  world.body_proximities(0, position, 0, 10.0, found);
  REQUIRE(found.size() == 1);
  CHECK(found.front().other.kind == ShapeRef::Kind::Wall);
  return found.front();
}

}  // namespace

TEST_CASE("box vs box, separated: face and rounded corner", "[world][box]") {
  const World world(slab_and_block());

  SECTION("block above the slab: 0.5 - 0.15 - 0.2 = 0.15") {
    const Proximity p = block_proximity(world, Vec2(0.0, 0.5));
    CHECK(p.distance == Approx(0.15).margin(test::kExact));
    test::check_near(p.normal, Vec2(0.0, 1.0));
    CHECK(p.point_on_query.y() == Approx(0.35).margin(test::kExact));
    CHECK(p.point_on_other.y() == Approx(0.2).margin(test::kExact));
  }
  SECTION("corner to corner: core gap |(0.09, 0.12)| = 0.15, minus 0.05 + 0.02 = 0.08") {
    const Proximity p = block_proximity(world, Vec2(0.67, 0.40));
    CHECK(p.distance == Approx(0.08).margin(test::kExact));
    test::check_near(p.normal, Vec2(0.6, 0.8));
    // Witness points: the core corners pushed out along the normal by each radius.
    test::check_near(p.point_on_other, Vec2(0.45 + 0.05 * 0.6, 0.15 + 0.05 * 0.8));
    test::check_near(p.point_on_query, Vec2(0.67 - 0.13 - 0.02 * 0.6, 0.40 - 0.13 - 0.02 * 0.8));
  }
}

TEST_CASE("box vs box, overlapping: skins only, then cores", "[world][box]") {
  const World world(slab_and_block());

  SECTION("skins overlap, cores 0.02 apart: 0.02 - 0.07 = -0.05") {
    const Proximity p = block_proximity(world, Vec2(0.0, 0.3));
    CHECK(p.distance == Approx(-0.05).margin(test::kExact));
    test::check_near(p.normal, Vec2(0.0, 1.0));
  }
  SECTION("cores overlap by 0.08 in y (x: 0.48): depth 0.08 + 0.07, pushed out along +y") {
    const Proximity p = block_proximity(world, Vec2(0.1, 0.2));
    CHECK(p.distance == Approx(-0.15).margin(test::kExact));
    test::check_near(p.normal, Vec2(0.0, 1.0));
    CHECK(p.point_on_other.y() == Approx(0.2).margin(test::kExact));   // top of the slab
    CHECK(p.point_on_query.y() == Approx(0.05).margin(test::kExact));  // bottom of the block
  }
  SECTION("overlapping from the right: x is the shallow axis") {
    // Offset (0.5, 0.1): x overlap 0.58 - 0.5 = 0.08, y overlap 0.28 - 0.1 = 0.18.
    const Proximity p = block_proximity(world, Vec2(0.5, 0.1));
    CHECK(p.distance == Approx(-0.15).margin(test::kExact));
    test::check_near(p.normal, Vec2(1.0, 0.0));
  }
}

TEST_CASE("box vs box signed distance is continuous and its gradient is the normal", "[world][box]") {
  const World world(slab_and_block());
  const double h = 1e-4;
  auto expected = [](const Vec2& offset) {
    const Vec2 q = offset.cwiseAbs() - Vec2(0.58, 0.28);
    return q.cwiseMax(0.0).norm() + std::min(q.maxCoeff(), 0.0) - 0.07;
  };
  for (double angle = 0.05; angle < 2.0 * M_PI; angle += 0.25) {
    for (double ring : {0.03, 0.07 - 1e-5, 0.07 + 1e-5, 0.1, 0.4}) {
      const Vec2 p((0.58 + ring) * std::cos(angle), (0.28 + ring) * std::sin(angle));
      if ((p.cwiseAbs() - Vec2(0.58, 0.28)).maxCoeff() < 0.01) continue;  // kinks inside the cores
      CAPTURE(p.x(), p.y());
      const Proximity here = block_proximity(world, p);
      CHECK(here.distance == Approx(expected(p)).margin(test::kExact));
      const Vec2 gradient((block_proximity(world, p + h * Vec2::UnitX()).distance -
                           block_proximity(world, p - h * Vec2::UnitX()).distance) / (2 * h),
                          (block_proximity(world, p + h * Vec2::UnitY()).distance -
                           block_proximity(world, p - h * Vec2::UnitY()).distance) / (2 * h));
      CHECK((gradient - here.normal).norm() < 1e-2);
    }
  }
  // Deep inside along y: the depth grows linearly, so the gradient is still the normal.
  for (double y : {0.12, 0.2, 0.25}) {
    const Vec2 p(0.05, y);
    CHECK(block_proximity(world, p).distance == Approx(expected(p)).margin(test::kExact));
    const double dy = (block_proximity(world, p + h * Vec2::UnitY()).distance -
                       block_proximity(world, p - h * Vec2::UnitY()).distance) / (2 * h);
    CHECK(dy == Approx(1.0).margin(1e-2));
  }
}

TEST_CASE("body_collides at a hypothetical position leaves the world unchanged", "[world][box]") {
  const World world(slab_and_block());
  CHECK(world.body_collides(0, Vec2(0.1, 0.2)));    // deep in the slab
  CHECK(world.body_collides(0, Vec2(0.0, 0.3)));    // skins overlap by 0.05
  CHECK_FALSE(world.body_collides(0, Vec2(0.0, 0.5)));
  CHECK_FALSE(world.body_collides(0, Vec2(0.67, 0.40)));  // corner gap 0.08
  CHECK(world.body_position(0) == Vec2(1.5, 1.5));
}

TEST_CASE("box_collides: an arbitrary rounded box in world coordinates", "[world][box]") {
  const World world(slab_and_block());
  // The block's footprint, inflated to 0.4 x 0.4 (corner radius 0.02), as object-as-agent does.
  CHECK(world.box_collides(RoundedBox{Vec2(0.0, 0.35), Vec2(0.4, 0.4), 0.02}));        // 0.35-0.2-0.2 < 0
  CHECK_FALSE(world.box_collides(RoundedBox{Vec2(0.0, 0.45), Vec2(0.4, 0.4), 0.02}));  // gap 0.05
  // Against the block itself (a body, at (1.5, 1.5)): ignorable.
  const RoundedBox on_block{Vec2(1.5, 1.3), Vec2(0.2, 0.2), 0.0};
  CHECK(world.box_collides(on_block));
  CHECK_FALSE(world.box_collides(on_block, body_bit(0)));
}

TEST_CASE("tolerance: collides only when deeper than the tolerance, touching never", "[world][box][disc]") {
  const World world(slab_and_block());
  // Block 5 mm into the slab (offset y = 0.345: 0.345 - 0.28 - 0.07 = -0.005).
  CHECK(world.body_collides(0, Vec2(0.0, 0.345)));
  CHECK(world.body_collides(0, Vec2(0.0, 0.345), 0, 0.004));
  CHECK_FALSE(world.body_collides(0, Vec2(0.0, 0.345), 0, 0.006));

  // The disc the same way: radius 0.2 at y = 0.395 penetrates the slab top (0.2) by 5 mm.
  CHECK(world.disc_collides(Vec2(0.0, 0.395), 0.2));
  CHECK(world.disc_collides(Vec2(0.0, 0.395), 0.2, 0, 0.004));
  CHECK_FALSE(world.disc_collides(Vec2(0.0, 0.395), 0.2, 0, 0.006));
  CHECK_FALSE(world.disc_collides(Vec2(0.0, 0.41), 0.2));
}

TEST_CASE("touching is not a collision (numbers exact in binary, so float adds no error)", "[world][box][disc]") {
  Scene scene = test::empty_scene();
  // A plate whose top is at y = -0.75 (core half extents (0.375, 0.125), corner radius 0.125).
  scene.walls.push_back(test::named_box("plate", Vec2(0.0, -1.0), Vec2(1.0, 0.5), 0.125));
  scene.bodies.push_back(test::body("cube", Vec2(1.5, 1.5), {test::named_box("cube", Vec2::Zero(), Vec2(0.5, 0.5), 0.125)}));
  const World world(scene);
  CHECK_FALSE(world.disc_collides(Vec2(0.0, -0.5), 0.25));
  CHECK(world.disc_collides(Vec2(0.0, -0.5), 0.25 + 1.0 / 1024));
  CHECK_FALSE(world.body_collides(0, Vec2(0.25, -0.5)));
  CHECK(world.body_collides(0, Vec2(0.25, -0.5 - 1.0 / 1024)));
  // Corner against corner, exactly touching: core corners (0.375, -0.875) and (0.375, -0.875) +
  // 0.25 * (0.6, 0.8), radii 0.125 + 0.125 = 0.25.
  const Vec2 touching = Vec2(0.375 + 0.125, -0.875 + 0.125) + 0.25 * Vec2(0.6, 0.8);
  std::vector<Proximity> found;
  world.body_proximities(0, touching, 0, 1.0, found);
  REQUIRE(found.size() == 1);
  CHECK(found[0].distance == Approx(0.0).margin(test::kExact));
  CHECK(found[0].normal.x() == Approx(0.6).margin(test::kExact));
  CHECK_FALSE(world.body_collides(0, touching, 0, 1e-6));
}

TEST_CASE("a stadium (corner radius = half the width) keeps its exact outline", "[world][box][disc]") {
  // 0.04 x 0.3 with r = 0.02: the core is a segment, widened to WorldParameters::min_core_half_extent
  // with the radius shrunk as much, so the outer extents stay 0.02 and 0.15.
  Scene scene = test::empty_scene();
  scene.walls.push_back(test::named_box("rod", Vec2::Zero(), Vec2(0.04, 0.3), 0.02));
  scene.bodies.push_back(test::body("cube", Vec2(1.5, 1.5), {test::named_box("cube", Vec2::Zero(), Vec2(0.3, 0.3), 0.02)}));
  const World world(scene);
  std::vector<Proximity> found;
  world.disc_proximities(Vec2(0.3, 0.0), 0.1, 0, 1.0, found);  // flat side: 0.3 - 0.02 - 0.1
  world.disc_proximities(Vec2(0.0, 0.5), 0.1, 0, 1.0, found);  // round end: 0.5 - 0.15 - 0.1
  REQUIRE(found.size() == 2);
  CHECK(found[0].distance == Approx(0.18).margin(test::kExact));
  CHECK(found[1].distance == Approx(0.25).margin(test::kExact));
  // GJK may stop at either end of the 2e-5 m core face: the normal tilts by up to 2e-5 / 0.37.
  CHECK(found[1].normal.y() == Approx(1.0).margin(1e-6));
  CHECK(std::abs(found[1].normal.x()) < 1e-4);

  // The cube centred on the rod: cores overlap, shallow axis x, depth 0.15 + 0.02.
  found.clear();
  world.body_proximities(0, Vec2(0.0, 0.0), 0, 0.0, found);
  REQUIRE(found.size() == 1);
  CHECK(found[0].distance == Approx(-0.17).margin(test::kExact));
  CHECK(std::abs(found[0].normal.x()) == Approx(1.0).margin(test::kExact));
}
