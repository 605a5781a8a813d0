// Smoothing of RRT-like paths: shorter and collision-free with fixed endpoints, or the input back.
#include "optimization/path_smoothing.hpp"
#include "manipulation_plan/polyline.hpp"
#include "optimization_scenes.hpp"
#include "world/world.hpp"

#include <catch2/catch.hpp>

using namespace segman;

namespace {

double length(const std::vector<Vec2>& path) { return path_length(path); }

}  // namespace

TEST_CASE("a short zig-zag in free space is smoothed into the straight line",
          "[optimization][smoothing]") {
  const KomoParameters params = test::with_solver(SEGMAN_EACH_SOLVER);
  const World world(test::corner());
  // 0.86 m long: 18 steps of 5 cm, one window (the second pass splits it at its straight middle).
  const std::vector<Vec2> zigzag = {Vec2(-0.5, 0.0),  Vec2(-0.35, 0.05), Vec2(-0.2, -0.05),
                                    Vec2(-0.05, 0.05), Vec2(0.1, -0.05), Vec2(0.25, 0.0)};
  const SmoothingResult result =
      smooth_path(world, zigzag, MovingShape::agent(0.2), params);
  INFO(result.reason);
  REQUIRE(result.smoothed);
  CHECK(result.windows == 3);
  CHECK(result.windows_smoothed == 3);
  CHECK(result.path.front() == zigzag.front());
  CHECK(result.path.back() == zigzag.back());
  // Nothing is near: the optimum between the fixed ends is the straight segment of 0.75 m.
  CHECK(length(result.path) == Approx(0.75).margin(1e-3));
  for (const Vec2& p : result.path) CHECK(std::abs(p.y()) < 1e-3);
}

TEST_CASE("a long zig-zag is smoothed window by window", "[optimization][smoothing]") {
  const KomoParameters params = test::with_solver(SEGMAN_EACH_SOLVER);
  const World world(test::corner());
  // 2.2 m: 44 steps, three windows per pass whose ends stay on the zig-zag in the first pass.
  const std::vector<Vec2> zigzag = {Vec2(-1.0, 0.0), Vec2(-0.7, 0.2), Vec2(-0.4, -0.2),
                                    Vec2(-0.1, 0.2), Vec2(0.2, -0.2), Vec2(0.5, 0.0)};
  const SmoothingResult result =
      smooth_path(world, zigzag, MovingShape::agent(0.2), params);
  INFO(result.reason);
  REQUIRE(result.smoothed);
  CHECK(result.windows >= 5);  // 3, then 2 or 3 over the shorter first result, shifted
  CHECK(result.windows_smoothed == result.windows);
  CHECK(result.path.front() == zigzag.front());
  CHECK(result.path.back() == zigzag.back());
  CHECK(length(result.path) < 0.8 * length(zigzag));
  CHECK(length(result.path) > 1.5);  // never shorter than the straight line
}

TEST_CASE("a path around the divider stays collision-free when smoothed",
          "[optimization][smoothing]") {
  const KomoParameters params = test::with_solver(SEGMAN_EACH_SOLVER);
  const World world(test::corner_with_divider());
  // Agent (r = 0.2) from the right of the divider (x = 0.25..0.35, top at y = 0.45) to its left,
  // over the top with a 0.1 m detour margin.
  const std::vector<Vec2> waypoints = {Vec2(0.9, -0.5), Vec2(0.75, 0.3), Vec2(0.7, 1.0),
                                       Vec2(0.3, 1.05), Vec2(-0.1, 1.0), Vec2(-0.15, 0.3),
                                       Vec2(-0.3, -0.5)};
  const MovingShape agent = MovingShape::agent(0.2);
  const SmoothingResult result = smooth_path(world, waypoints, agent, params);
  INFO(result.reason);
  REQUIRE(result.smoothed);
  CHECK(result.path.front() == waypoints.front());
  CHECK(result.path.back() == waypoints.back());
  CHECK(length(result.path) < length(waypoints));
  CHECK(find_penetrations(world, agent, result.path, 0, static_cast<int>(result.path.size()) - 1,
                          1e-3, 1e-3)
            .empty());
  // It still goes over the divider's top end: its disc passes above y = 0.45.
  double highest = -INFINITY;
  for (const Vec2& p : result.path) highest = std::max(highest, p.y());
  CHECK(highest >= 0.45 + 0.2);
}

TEST_CASE("a window that cannot be made collision-free keeps the input",
          "[optimization][smoothing]") {
  const KomoParameters params = test::with_solver(SEGMAN_EACH_SOLVER);
  const World world(test::corner());
  // 0.82 m (17 steps): its end (1.9, 0) puts the agent 0.15 m deep into the right wall (x = 1.95),
  // so every window ending there fails its dense check and keeps the input's polyline, while the
  // second pass's free first half is smoothed.
  const std::vector<Vec2> into_wall = {Vec2(1.1, 0.0), Vec2(1.5, 0.1), Vec2(1.9, 0.0)};
  const SmoothingResult result =
      smooth_path(world, into_wall, MovingShape::agent(0.2), params);
  CHECK(result.windows == 3);
  CHECK(result.windows_smoothed == 1);
  CHECK_FALSE(result.reason.empty());
  CHECK(result.path.front() == into_wall.front());
  CHECK(result.path.back() == into_wall.back());
  // From the kept window's start on, the path is the input's: on its last edge, y = (1.9 - x) / 4.
  for (const Vec2& p : result.path) {
    if (p.x() >= 1.5) CHECK(p.y() == Approx((1.9 - p.x()) / 4.0).margin(1e-9));
  }
}

TEST_CASE("smoothing an object-as-agent path keeps the body and its clearance free",
          "[optimization][smoothing]") {
  const KomoParameters params = test::with_solver(SEGMAN_EACH_SOLVER);
  const Scene scene = test::corner_with_divider();
  const World world(scene);
  const int obj = scene.goal_object_index();
  // The goal object alone, kept 5 cm from everything, over the divider's top end.
  const MovingShape object = MovingShape::object(obj, 0.05);
  const std::vector<Vec2> waypoints = {Vec2(1.6, -1.6), Vec2(0.8, -0.3), Vec2(0.6, 0.8),
                                       Vec2(0.0, 0.8), Vec2(-0.3, -0.3)};
  const SmoothingResult result = smooth_path(world, waypoints, object, params);
  INFO(result.reason);
  REQUIRE(result.smoothed);
  CHECK(length(result.path) < length(waypoints));
  for (const Vec2& p : result.path) {
    CHECK(is_free(world, object, p, 1e-3));
  }
}
