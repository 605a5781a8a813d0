// Shortest paths among configuration-space rounded boxes: the obstacles' Minkowski sums, their
// inscribed polygons, and path lengths worked out by hand.
#include "motion/free_space.hpp"
#include "motion/shortest_path.hpp"
#include "motion_scenes.hpp"
#include "scene/scene_json.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <string>

using namespace segman;

namespace {

/// One wall, 0.2 m x 2.0 m with square corners, centred at the origin; the agent (r = 0.2) on
/// its left at (-1, 0); no outer walls (an arena of 6 m x 6 m).
Scene one_wall() {
  Scene scene;
  scene.task = "one-wall";
  scene.arena_min = Vec2(-3, -3);
  scene.arena_max = Vec2(3, 3);
  scene.walls = {test::wall_box("wall", 0.0, 0.0, 0.2, 2.0, 0.0)};
  scene.agent.position = Vec2(-1, 0);
  scene.agent.radius = 0.2;
  scene.bodies = {test::box_body("obj", -2.5, -2.5, 0.2, 0.2)};
  scene.goal.center = Vec2(-2.5, 2.5);
  return scene;
}

/// Going round the wall from (-1, 0) to (1, 0), by hand: the disc's obstacle is the wall grown by
/// 0.2 m, a rounded box with core corners (+-0.1, +-1.0) and radius 0.2. The path runs tangent from
/// (-1, 0) to the circle about (-0.1, 1.0) (distance sqrt(0.9^2 + 1^2) = sqrt(1.81), tangent
/// sqrt(1.81 - 0.04) = 1.330413), round it by atan2(1, 0.9) + asin(0.2 / sqrt(1.81)) = 0.987188 rad
/// (0.197438 m of arc), 0.2 m across the top, and the same again down to (1, 0):
/// 2 (1.330413 + 0.197438) + 0.2 = 3.255702 m.
constexpr double kRoundTheWall = 3.255702;

}  // namespace

TEST_CASE("shortest path: a configuration-space obstacle is the Minkowski sum", "[motion][shortest]") {
  // A 0.3 x 0.3 box (radius 0.02) at (1, 2), the moving box 0.2 x 0.4 (radius 0.01) at (0.35, 0)
  // from the agent: centres subtract, sizes and radii add.
  const RoundedBox sum = configuration_obstacle(RoundedBox{Vec2(1, 2), Vec2(0.3, 0.3), 0.02},
                                                RoundedBox{Vec2(0.35, 0), Vec2(0.2, 0.4), 0.01});
  CHECK(sum.center.isApprox(Vec2(0.65, 2)));
  CHECK(sum.size.isApprox(Vec2(0.5, 0.7)));
  CHECK(sum.corner_radius == Approx(0.03));
}

TEST_CASE("shortest path: inscribed polygons lie inside the shrunk box, arcs within the sagitta",
          "[motion][shortest]") {
  const RoundedBox box{Vec2(0.5, -0.5), Vec2(0.6, 2.4), 0.2};
  const auto polygon = inscribed_polygon(box, 1e-3, 1e-3);
  REQUIRE(polygon);
  // sag 1 mm on r = 0.199: chords of at most 2 acos(1 - 1/199) = 0.2005 rad, 8 per quarter arc,
  // 9 points on each, 36 in all.
  CHECK(polygon->vertices.size() == 36);
  for (const Vec2& v : polygon->vertices) {
    // Every vertex on the shrunk boundary: 1 mm inside the box.
    const double d = rounded_box_distance(RoundedBox{v, Vec2::Zero(), 0.0}, box);
    CHECK(d == Approx(-1e-3).margin(1e-9));
  }
  CHECK(polygon->lower.isApprox(Vec2(0.5 - 0.299, -0.5 - 1.199)));
  // A sharp box keeps its four corners; a box thinner than twice the shrink is gone.
  CHECK(inscribed_polygon(RoundedBox{Vec2::Zero(), Vec2(1, 1), 0.0}, 0.0, 1e-3)->vertices.size() == 4);
  CHECK_FALSE(inscribed_polygon(RoundedBox{Vec2::Zero(), Vec2(1, 1e-3), 0.0}, 1e-3, 1e-3));
}

TEST_CASE("shortest path: a free straight line is the path", "[motion][shortest]") {
  const Scene scene = one_wall();
  const SegmentSpace space = segment_space(scene, scene.initial_configuration(),
                                           Segment{Segment::Kind::Transit, "", Vec2::Zero(), {}});
  const PolygonPath path =
      shortest_path_in(space, Vec2(-1, 0), Vec2(-1, 1.5), ShortestPathParameters::lower_bound());
  REQUIRE(path.found);
  CHECK(path.points.size() == 2);
  CHECK(path.length == Approx(1.5));
}

TEST_CASE("shortest path: round one wall, the length worked out by hand", "[motion][shortest]") {
  const Scene scene = one_wall();
  const SegmentSpace space = segment_space(scene, scene.initial_configuration(),
                                           Segment{Segment::Kind::Transit, "", Vec2::Zero(), {}});
  // The lower bound: the boxes 1 mm smaller and the arcs cut by chords only shorten the way (by
  // about 2 mm of arc and 1 mm of chords here), never lengthen it.
  const PolygonPath bound =
      shortest_path_in(space, Vec2(-1, 0), Vec2(1, 0), ShortestPathParameters::lower_bound());
  REQUIRE(bound.found);
  CHECK(bound.length <= kRoundTheWall);
  CHECK(bound.length >= kRoundTheWall - 0.005);
  // The candidate path of the shortening: the obstacle 0.25 mm smaller, chords of 0.5 mm sagitta.
  const PolygonPath candidate =
      shortest_path_in(space, Vec2(-1, 0), Vec2(1, 0), ShortestPathParameters::candidate());
  REQUIRE(candidate.found);
  CHECK(candidate.length <= kRoundTheWall);
  CHECK(candidate.length >= kRoundTheWall - 0.0015);
  CHECK(candidate.length >= bound.length);
  const RoundedBox wall = scene.walls[0].box;
  double deepest = 0.0;
  for (std::size_t i = 1; i < candidate.points.size(); ++i)
    for (int k = 0; k <= 100; ++k) {
      const Vec2 p = candidate.points[i - 1] + (candidate.points[i] - candidate.points[i - 1]) * (k / 100.0);
      deepest = std::min(deepest, rounded_box_distance(RoundedBox{p, Vec2(0.4, 0.4), 0.2}, wall));
    }
  CHECK(deepest >= -7.5e-4 - 1e-9);
  // Over the top, not below (the wall is centred: both ways are as long, the search takes one).
  for (const Vec2& p : candidate.points) CHECK(std::abs(p.y()) <= 1.2 + 1e-9);
}

TEST_CASE("shortest path: the arena bounds the reference point", "[motion][shortest]") {
  // The wall reaches the arena's top: with the arena 1.3 m high above the origin, the agent
  // (r = 0.2) cannot pass above the wall's end at y = 1.0 (it needs 1.4), so it goes below.
  Scene scene = one_wall();
  scene.arena_max = Vec2(3, 1.3);
  const SegmentSpace space = segment_space(scene, scene.initial_configuration(),
                                           Segment{Segment::Kind::Transit, "", Vec2::Zero(), {}});
  CHECK(space.upper.y() == Approx(1.1));
  const PolygonPath path =
      shortest_path_in(space, Vec2(-1, 0), Vec2(1, 0), ShortestPathParameters::candidate());
  REQUIRE(path.found);
  CHECK(path.length == Approx(kRoundTheWall).margin(0.001));
  for (const Vec2& p : path.points) CHECK(p.y() <= 0.0 + 1e-9);
}

TEST_CASE("shortest path: a carried box widens the obstacles", "[motion][shortest]") {
  // Carrying a 0.2 x 0.2 box (square corners) 0.3 m ahead of the agent in x: the obstacles are the
  // wall grown by the disc and the wall grown by the box, shifted by the offset.
  const Scene scene = one_wall();
  Configuration before = scene.initial_configuration();
  const Segment carry{Segment::Kind::Transfer, "obj", Vec2(0.0, 0.3), {}};
  Scene square = scene;
  square.bodies[0].parts[0].box.corner_radius = 0.0;
  const SegmentSpace space = segment_space(square, before, carry);
  // Walls x moving parts: wall + disc and wall + box; the body itself is not an obstacle.
  REQUIRE(space.obstacles.size() == 2);
  CHECK(space.obstacles[1].center.isApprox(Vec2(0.0, -0.3)));
  CHECK(space.obstacles[1].size.isApprox(Vec2(0.4, 2.2)));
  // The box sticks out 0.4 m above the agent: the reference point stays 0.4 below the top.
  CHECK(space.upper.y() == Approx(3 - 0.4));
  // Round the wall, from (-1, 0) to (1, 0): over the top the box's obstacle ends at y = 0.8, below
  // the disc's 1.2, so the way over the top is as long as without the box; below, the box's
  // obstacle reaches y = -1.4, past the disc's -1.2, so that way is longer.
  const PolygonPath path =
      shortest_path_in(space, Vec2(-1, 0), Vec2(1, 0), ShortestPathParameters::candidate());
  REQUIRE(path.found);
  CHECK(path.length == Approx(kRoundTheWall).margin(0.001));
}

TEST_CASE("shortest path: an endpoint inside an obstacle", "[motion][shortest]") {
  const Scene scene = one_wall();
  const SegmentSpace space = segment_space(scene, scene.initial_configuration(),
                                           Segment{Segment::Kind::Transit, "", Vec2::Zero(), {}});
  // 0.5 mm deep against the wall's left side (the grown wall's side is at x = -0.3), going away.
  const Vec2 start(-0.2995, 0.0), goal(-1.0, 0.5);
  // The lower bound leaves that obstacle out: the straight line, sqrt(0.7005^2 + 0.5^2).
  const PolygonPath bound = shortest_path_in(space, start, goal, ShortestPathParameters::lower_bound());
  REQUIRE(bound.found);
  CHECK(bound.length == Approx(std::sqrt(0.7005 * 0.7005 + 0.25)));
  // A path that must leave (the true obstacle, not shrunk) goes through the nearest side first
  // (0.5 mm to x = -0.3), then straight: 0.0005 + sqrt(0.7^2 + 0.5^2).
  const ShortestPathParameters leaving{0.0, 5e-4, InsideEndpoint::Leave, 0.0};
  const PolygonPath candidate = shortest_path_in(space, start, goal, leaving);
  REQUIRE(candidate.found);
  REQUIRE(candidate.points.size() == 3);
  CHECK(candidate.points.front() == start);
  CHECK(candidate.points.back() == goal);
  CHECK(candidate.points[1].x() == Approx(-0.3).margin(1e-8));
  CHECK(candidate.length == Approx(5e-4 + std::sqrt(0.74)).margin(1e-7));
}

TEST_CASE("shortest path: the lower bound of a plan adds its segments", "[motion][shortest]") {
  const Scene scene = one_wall();
  Plan plan;
  plan.append(Segment{Segment::Kind::Transit, "", Vec2::Zero(), {{-1, 0}, {-1, -1.5}, {1, -1.5}, {1, 0}}});
  plan.append(Segment{Segment::Kind::Transit, "", Vec2::Zero(), {{1, 0}}});  // merged: one point more
  const double bound = agent_path_lower_bound(scene, plan);
  CHECK(bound <= kRoundTheWall);
  CHECK(bound >= kRoundTheWall - 0.005);
}

TEST_CASE("shortest path: obstacles no path of the given length reaches are left out",
          "[motion][shortest]") {
  // Round the wall from (-1, 0) to (1, 0) is 3.2557 m. Given 3.3 m (a free path of that length
  // known), the wall is within reach and the result is the same; given 1.3 m, no point of the
  // wall's obstacle (x in [-0.3, 0.3]) is within 1.3 m of both ends together (its nearest points
  // are 0.7 m from each, 1.4 m together), it is left out and the straight line remains: shorter,
  // as the shorter length asks for.
  const Scene scene = one_wall();
  const SegmentSpace space = segment_space(scene, scene.initial_configuration(),
                                           Segment{Segment::Kind::Transit, "", Vec2::Zero(), {}});
  const auto bound = ShortestPathParameters::lower_bound();
  const PolygonPath all = shortest_path_in(space, Vec2(-1, 0), Vec2(1, 0), bound);
  const PolygonPath reach = shortest_path_in(space, Vec2(-1, 0), Vec2(1, 0), bound, 3.3);
  REQUIRE(reach.found);
  CHECK(reach.length == Approx(all.length).margin(1e-12));
  const PolygonPath near = shortest_path_in(space, Vec2(-1, 0), Vec2(1, 0), bound, 1.3);
  REQUIRE(near.found);
  CHECK(near.length == Approx(2.0));
}

TEST_CASE("shortest path: the same wall as a turned box and as a polygon bounds the same length",
          "[motion][shortest][planar]") {
  // one_wall()'s 0.2 x 2.0 wall written as a 2.0 x 0.2 box turned by 90 degrees, and as a
  // polygon of its four corners: the same shape, so the same path of kRoundTheWall round it,
  // now through the Minkowski sums of convex cores (the agent's disc: a point core).
  const double quarter = std::acos(-1.0) / 2;
  for (const RoundedBox& wall :
       {RoundedBox{Vec2::Zero(), Vec2(2.0, 0.2), 0.0, quarter},
        RoundedBox{Vec2::Zero(), Vec2::Zero(), 0.0, 0.0, ShapeKind::Polygon,
                   {Vec2(-0.1, -1.0), Vec2(0.1, -1.0), Vec2(0.1, 1.0), Vec2(-0.1, 1.0)}}}) {
    Scene scene = one_wall();
    scene.walls[0].box = wall;
    const Segment walk{Segment::Kind::Transit, "", Vec2::Zero(), {}};
    const SegmentSpace space = segment_space(scene, scene.initial_configuration(), walk);
    const RoundedBox& obstacle = space.obstacles.front();
    // The disc grows the wall by its radius, in the wall's own form.
    CHECK(obstacle.kind == wall.kind);
    CHECK(core_vertices(obstacle).size() == 4);
    CHECK(obstacle.corner_radius == Approx(0.2));
    const PolygonPath bound =
        shortest_path_in(space, Vec2(-1, 0), Vec2(1, 0), ShortestPathParameters::lower_bound());
    REQUIRE(bound.found);
    CHECK(bound.length <= kRoundTheWall);
    CHECK(bound.length >= kRoundTheWall - 0.005);
  }
}

TEST_CASE("shortest path: a turned square's obstacle is inscribed in the true one", "[motion][shortest][planar]") {
  // A sharp 0.4 x 0.4 square turned by 45 degrees against a disc of radius 0.1: the obstacle is
  // the diamond |x| + |y| <= 0.2 sqrt 2 grown by 0.1; every vertex of its inscribed polygon
  // (shrunk 1 mm, chords of 1 mm sagitta) is 1 mm inside: 0.099 from the diamond.
  const double r2 = std::sqrt(2.0);
  const RoundedBox sum = configuration_obstacle(RoundedBox{Vec2(1, 0), Vec2(0.4, 0.4), 0.0, std::acos(-1.0) / 4},
                                                make_disc(Vec2::Zero(), 0.1));
  // The disc grows the square by its radius: the same turned square, skin 0.1.
  const std::vector<Vec2> core = core_vertices(sum);
  REQUIRE(core.size() == 4);
  CHECK(sum.corner_radius == Approx(0.1));
  for (const Vec2& v : core) CHECK(std::abs(v.x() - 1) + std::abs(v.y()) == Approx(0.2 * r2));
  const auto polygon = inscribed_polygon(sum, 1e-3, 1e-3);
  REQUIRE(polygon);
  for (const Vec2& v : polygon->vertices) {
    // Distance from v - (1, 0) to the diamond: to its nearest face or vertex.
    const Vec2 p = (v - Vec2(1, 0)).cwiseAbs();
    const double face = (p.x() + p.y() - 0.2 * r2) / r2;
    const Vec2 corner_x(0.2 * r2, 0.0), corner_y(0.0, 0.2 * r2);
    const bool beyond_x = p.x() - p.y() > 0.2 * r2, beyond_y = p.y() - p.x() > 0.2 * r2;
    const double d = beyond_x ? (p - corner_x).norm() : beyond_y ? (p - corner_y).norm() : face;
    CHECK(d == Approx(0.099).margin(1e-9));
  }
}

TEST_CASE("shortest path: a walk keeps its clearance where the corridor leaves room, less only where narrower",
          "[motion][shortest][clearance]") {
  // tests/data/scene/ring-corridor.json: a 0.3 m corridor round a block (corner (-0.5, 0.5)); the
  // walk from (-0.65, 0) to (0, 0.65) goes round that corner. By hand, for a disc obstacle of
  // radius R = r + kept about the corner: the start and the goal are d = sqrt(0.15^2 + 0.5^2)
  // from it, each tangent sqrt(d^2 - R^2) long, and the arc between the tangent points turns by
  // 2 pi - acos(-0.15 / 0.2725) - 2 acos(R / d). r = 0.135, kept 1 mm (R = 0.136): 1.214019 m;
  // r = 0.1496, kept 0 (the corridor is 0.8 mm wider than the agent): 1.234991 m.
  Scene scene = load_scene(std::string(SEGMAN_TEST_DATA_DIR) + "/scene/ring-corridor.json");
  const Vec2 start(-0.65, 0.0), goal(0.0, 0.65);
  const Segment transit{Segment::Kind::Transit, "", Vec2::Zero(), {}};
  const auto closest = [&](const std::vector<Vec2>& path) {
    const std::vector<double> each = obstacle_clearances(
        segment_obstacles(scene, scene.initial_configuration(), transit), path, 1.0);
    return *std::min_element(each.begin(), each.end());
  };
  {
    const SegmentSpace space = segment_space(scene, scene.initial_configuration(), transit);
    const PolygonPath walk = shortest_path_keeping(space, start, goal, 1e-3);
    REQUIRE(walk.found);
    CHECK(closest(walk.points) >= 1e-3 - 1e-9);
    // Enclosing polygons: a little longer than the arc, by less than a millimetre here.
    CHECK(walk.length >= 1.214019 - 1e-6);
    CHECK(walk.length <= 1.214019 + 1e-3);
    // The rule the walk used before: the block's corner 0.25 mm smaller, inscribed chords; the
    // path rides into the wall (what a plan's exact clearance found below zero).
    const PolygonPath candidate =
        shortest_path_in(space, start, goal, ShortestPathParameters::candidate());
    REQUIRE(candidate.found);
    CHECK(closest(candidate.points) < 0.0);
  }
  {
    // The corridor 0.4 mm wider than the agent on each side: 1 mm cannot be kept anywhere along
    // it, so the walk keeps what the corridor allows (none) instead of finding no path, and never
    // penetrates.
    scene.agent.radius = 0.1496;
    const SegmentSpace space = segment_space(scene, scene.initial_configuration(), transit);
    const PolygonPath walk = shortest_path_keeping(space, start, goal, 1e-3);
    REQUIRE(walk.found);
    CHECK(closest(walk.points) >= -1e-9);
    CHECK(closest(walk.points) < 1e-3);
    CHECK(walk.length >= 1.234991 - 1e-6);
    CHECK(walk.length <= 1.234991 + 1e-3);
  }
  {
    // Exactly as wide as the agent: only the candidate rule's 0.25 mm open it; at most 0.75 mm deep.
    scene.agent.radius = 0.15;
    const SegmentSpace space = segment_space(scene, scene.initial_configuration(), transit);
    const PolygonPath walk = shortest_path_keeping(space, start, goal, 1e-3);
    REQUIRE(walk.found);
    CHECK(closest(walk.points) >= -7.5e-4 - 1e-9);
  }
}
