// The bottleneck detector: saddles of the clearance field, against hand-worked scenes and the
// reference scenes' passages.
#include "motion/bottlenecks.hpp"
#include "motion_scenes.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <utility>
#include <string>

using namespace segman;

namespace {

/// The bottlenecks with the goal object `obj` (body 0 in the test scenes) out of the way.
std::vector<Bottleneck> bottlenecks_of(const Scene& scene) {
  const World world(scene);
  return find_bottlenecks(world, body_bit(scene.goal_object_index()));
}

/// The empty arena split by a wall along x = 0 with a 0.5 m gap at y in [0.25, 0.75].
Scene wall_with_gap() {
  Scene scene = test::empty_arena();
  scene.walls.push_back(test::wall_box("lower", 0.0, -0.875, 0.1, 2.25));
  scene.walls.push_back(test::wall_box("upper", 0.0, 1.375, 0.1, 1.25));
  return scene;
}

bool near(const Bottleneck& b, const Vec2& p, double tolerance) {
  return (b.position - p).norm() <= tolerance + 1e-9;
}

}  // namespace

TEST_CASE("a gap in a wall is one bottleneck at its middle, crossed along the wall's normal") {
  const std::vector<Bottleneck> found = bottlenecks_of(wall_with_gap());
  REQUIRE(found.size() == 1);
  const Bottleneck& gap = found[0];
  // Cell centres lie at -2.04 + 0.02 k, so (0, 0.5) is one.
  CHECK(near(gap, Vec2(0.0, 0.5), 0.02));
  CHECK(std::abs(gap.through.x()) == 1.0);
  CHECK(gap.through.y() == 0.0);
  // The walls' cores end at y = 0.23 and 0.77 with corner radius 0.02, so over |x| <= 0.03 (the
  // flat tops of the 0.1 m thick walls) c = 0.25 exactly; at |x| = 0.05 (the walls' sides) it is
  // hypot(0.02, 0.27) - 0.02 = 0.2507. Any cell across the wall is within 1 mm of 0.25.
  CHECK(gap.clearance == Approx(0.25).margin(1e-3));
}

TEST_CASE("the empty arena has no bottleneck, not even in its corners") {
  // In a corner c = min(distance to either wall) rises out of the corner along the diagonal
  // ridge: a dead end, no saddle. The centre (c = 1.95) is beyond max_clearance.
  CHECK(bottlenecks_of(test::empty_arena()).empty());
  const Scene scene = test::empty_arena();
  const World world(scene);
  BottleneckParameters everything;
  everything.max_clearance = 2.5;
  CHECK(find_bottlenecks(world, body_bit(0), everything).empty());
}

TEST_CASE("a straight corridor has bottlenecks at its two mouths and none along its length") {
  Scene scene = test::empty_arena();
  // Inner faces at y = +-0.3 (c = 0.3) over x in [-0.8, 0.8]; the walls' ends are 1.15 m from the
  // outer walls, wider than 2 x max_clearance, so nothing else is a passage.
  scene.walls.push_back(test::wall_box("corridor_low", 0.0, -0.35, 1.6, 0.1));
  scene.walls.push_back(test::wall_box("corridor_high", 0.0, 0.35, 1.6, 0.1));
  const std::vector<Bottleneck> found = bottlenecks_of(scene);
  REQUIRE(found.size() == 2);
  for (const Bottleneck& mouth : found) {
    INFO("mouth at " << mouth.position.transpose());
    // The flat faces end at |x| = 0.78; c rises past them by 2.5 mm at 0.82.
    CHECK(std::abs(mouth.position.x()) >= 0.76);
    CHECK(std::abs(mouth.position.x()) <= 0.84);
    CHECK(std::abs(mouth.position.y()) <= 0.02 + 1e-9);
    CHECK(mouth.through == Vec2::UnitX());
    CHECK(mouth.clearance == Approx(0.3).margin(2e-3));
  }
  CHECK(found[0].position.x() * found[1].position.x() < 0);  // one at each end
}

TEST_CASE("a body not ignored is an obstacle: the gaps beside it are bottlenecks") {
  // obj (0.3 x 0.3 at (1.5, -1.5)) leaves 0.3 m to the back wall and to the bottom wall.
  const Scene scene = test::empty_arena();
  const World world(scene);
  CHECK(find_bottlenecks(world, body_bit(0)).empty());
  std::vector<Bottleneck> found = find_bottlenecks(world, 0);
  REQUIRE(found.size() == 2);
  // Both have c = 0.15 up to float noise, which then decides their order: sort by x here.
  if (found[0].position.x() > found[1].position.x()) std::swap(found[0], found[1]);
  CHECK(near(found[0], Vec2(1.5, -1.8), 0.02));  // below obj
  CHECK(found[0].through == Vec2::UnitX());
  CHECK(near(found[1], Vec2(1.8, -1.5), 0.02));  // beside it
  CHECK(found[1].through == Vec2::UnitY());
  for (const Bottleneck& gap : found) CHECK(gap.clearance == Approx(0.15).margin(1e-3));
}

TEST_CASE("cracks and passages wider than max_clearance are no bottlenecks") {
  Scene scene = test::empty_arena();
  // A 2 cm crack in a wall across the arena (c <= 1 cm < min_clearance) ...
  scene.walls.push_back(test::wall_box("lower", 0.0, -1.0, 0.1, 2.0));
  scene.walls.push_back(test::wall_box("upper", 0.0, 1.01, 0.1, 1.98));
  CHECK(bottlenecks_of(scene).empty());
  // ... and a 1.2 m gap (c = 0.6 > 0.5).
  scene.walls.back() = test::wall_box("upper", 0.0, 1.3, 0.1, 1.4);
  scene.walls[scene.walls.size() - 2] = test::wall_box("lower", 0.0, -1.3, 0.1, 1.4);
  CHECK(bottlenecks_of(scene).empty());
}

TEST_CASE("the result is sorted by clearance and deterministic") {
  const Scene scene = test::maze_hard();
  const World world(scene);
  const std::vector<Bottleneck> a = find_bottlenecks(world, body_bit(scene.goal_object_index()));
  const std::vector<Bottleneck> b = find_bottlenecks(world, body_bit(scene.goal_object_index()));
  REQUIRE(a.size() == b.size());
  for (std::size_t k = 0; k < a.size(); ++k) {
    CHECK(a[k].position == b[k].position);
    if (k > 0) CHECK(a[k - 1].clearance <= a[k].clearance);
  }
}

TEST_CASE("Maze Hard: the goal room's entrance and the mouths of both corridors") {
  const std::vector<Bottleneck> found = bottlenecks_of(test::maze_hard());
  CHECK(found.size() == 5);
  const auto has = [&](const Vec2& p, double tolerance, const Vec2& through, double clearance) {
    for (const Bottleneck& b : found)
      if (near(b, p, tolerance) && b.through == through &&
          std::abs(b.clearance - clearance) <= 0.01)
        return true;
    return false;
  };
  // Between wall8_h's end (x = -1.5, y in [0.95, 1.05]) and wall1_v (x = -1.05, y >= 1.05): the
  // cores' corners (-1.52, 1.03) and (-1.03, 1.07) are 0.4916 apart, c = 0.2258 midway.
  CHECK(has(Vec2(-1.275, 1.05), 0.05, Vec2::UnitY(), 0.2258));
  // The vertical corridor x in [-1.4, -1.05] (c = 0.175, narrower than the 0.18 agent) over
  // y in [-0.4, 0.5] ...
  CHECK(has(Vec2(-1.225, -0.4), 0.05, Vec2::UnitY(), 0.175));
  CHECK(has(Vec2(-1.225, 0.5), 0.05, Vec2::UnitY(), 0.175));
  // ... and the horizontal one y in [0.55, 0.95] (c = 0.2) over x in [-0.95, -0.05]. (0.75 is no
  // cell centre: the cells beside it have c = 0.19.)
  CHECK(has(Vec2(-0.95, 0.75), 0.05, Vec2::UnitX(), 0.195));
  CHECK(has(Vec2(-0.05, 0.75), 0.05, Vec2::UnitX(), 0.195));
}

TEST_CASE("Wall Easy: the gaps at both ends of the wall, whose walls are bodies") {
  const Scene scene = load_scene(std::string(SEGMAN_SCENES_DIR) + "/wall-easy.json");
  const World world(scene);
  const std::vector<Bottleneck> found = bottlenecks_of(scene);
  REQUIRE(found.size() == 2);
  // wall2_h spans x in [-1.49, 1.21] at y = -1.2; the outer walls' faces are at x = -+1.95.
  CHECK(near(found[0], Vec2(-1.72, -1.2), 0.02));
  CHECK(found[0].clearance == Approx(0.23).margin(1e-3));
  CHECK(found[0].through == Vec2::UnitY());
  CHECK(near(found[1], Vec2(1.58, -1.2), 0.02));
  CHECK(found[1].clearance == Approx(0.37).margin(1e-3));
  CHECK(found[1].through == Vec2::UnitY());
  // With every body an obstacle the object (0.3 x 0.3 at (-0.9, -1.5)) adds its own gaps to
  // wall2_h and to the bottom wall; it does not touch these two.
  const std::vector<Bottleneck> all = find_bottlenecks(world, 0);
  CHECK(all.size() > 2);
  for (const Vec2& p : {Vec2(-1.72, -1.2), Vec2(1.58, -1.2)})
    CHECK(std::any_of(all.begin(), all.end(),
                      [&](const Bottleneck& b) { return near(b, p, 0.02); }));
}

TEST_CASE("find_bottlenecks rejects bad parameters") {
  const Scene scene = test::empty_arena();
  const World world(scene);
  BottleneckParameters p;
  p.cell = 0.0;
  CHECK_THROWS_AS(find_bottlenecks(world, 0, p), std::invalid_argument);
  p = BottleneckParameters{};
  p.max_clearance = -1.0;
  CHECK_THROWS_AS(find_bottlenecks(world, 0, p), std::invalid_argument);
  p = BottleneckParameters{};
  p.flat_tolerance_in_cells = 1.0;
  CHECK_THROWS_AS(find_bottlenecks(world, 0, p), std::invalid_argument);
}
