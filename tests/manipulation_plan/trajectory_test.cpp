// Timed trajectories (manipulation_plan/trajectory.hpp) against durations worked out by hand.
#include "manipulation_plan/trajectory.hpp"

#include <catch2/catch.hpp>

#include <cmath>

using namespace segman;

namespace {
Segment transit(std::vector<Vec2> path) { return Segment{Segment::Kind::Transit, "", Vec2::Zero(), std::move(path)}; }
}  // namespace

TEST_CASE("trajectory: a straight segment, rest to rest", "[manipulation_plan][trajectory]") {
  const TrajectoryParameters p;  // agent 0.5 m/s, 0.5 m/s^2; carrying 0.25 m/s, 0.25 m/s^2
  // 2 m: 1 s (0.25 m) up to 0.5 m/s, 1.5 m at it (3 s), 1 s down: 5 s.
  CHECK(path_duration({{0, 0}, {2, 0}}, 0.5, 0.5, 1e-3) == Approx(5.0).epsilon(1e-12));
  // 0.2 m is too short to reach the top speed: up to sqrt(0.5 * 0.2) = 0.316 m/s and down, 2 x 0.632 s.
  CHECK(path_duration({{0, 0}, {0, 0.2}}, 0.5, 0.5, 1e-3) == Approx(2 * std::sqrt(0.2 / 0.5)).epsilon(1e-12));
  // Carrying, 2 m: 1 s (0.125 m) up to 0.25 m/s, 1.75 m at it (7 s), 1 s down: 9 s.
  const Segment carry{Segment::Kind::Transfer, "obj", Vec2(0.3, 0), {{0, 0}, {1, 0}, {2, 0}}};
  const TimedSegment timed = time_segment(carry, p);
  CHECK(timed.duration_s == Approx(9.0).epsilon(1e-12));
  CHECK(timed.samples.front().t == 0.0);
  CHECK(timed.samples.back().t == Approx(9.0));
  CHECK(timed.samples.back().agent == Vec2(2, 0));
  // Half way in time, half way along (the profile is symmetric).
  const auto middle = std::find_if(timed.samples.begin(), timed.samples.end(),
                                   [](const TimedPoint& s) { return std::abs(s.t - 4.5) < 1e-9; });
  REQUIRE(middle != timed.samples.end());
  CHECK(middle->agent.x() == Approx(1.0).epsilon(1e-9));
}

TEST_CASE("trajectory: a right-angle bend rounded within 1 mm", "[manipulation_plan][trajectory]") {
  // (0,0) -> (1,0) -> (1,1), 0.5 m/s, 0.5 m/s^2, 1 mm deviation: the arc starts s = 1 mm /
  // tan(22.5 deg) = 2.4142 mm before the corner, radius 2.4142 mm, 3.7922 mm long, taken at
  // sqrt(0.5 * 0.0024142) = 0.034743 m/s (0.109150 s). Each line (0.9975858 m): 1 s up to 0.5 m/s
  // (0.25 m), 0.930513 s down to the arc's speed (0.248793 m), 0.498793 m at 0.5 m/s (0.997586 s):
  // 2.928099 s. Together 5.965348 s, against 6 s stopping at a sharp corner.
  const TrajectoryParameters p;
  CHECK(path_duration({{0, 0}, {1, 0}, {1, 1}}, 0.5, 0.5, 1e-3) == Approx(5.965347546785947).epsilon(1e-9));
  const Plan plan{"t", "hand", 1, 0.0, {transit({{0, 0}, {1, 0}, {1, 1}})}};
  const TimedPlan timed = time_plan(plan, p);
  CHECK(timed.duration_s == Approx(5.965347546785947).epsilon(1e-9));
  CHECK_FALSE(trajectory_mismatch(plan, timed, p));
  // The rounded corner: the closest sample to (1, 0) is 1 mm away at most, and none is farther
  // than 1 mm from the polyline (trajectory_mismatch checks it).
  double closest = 1.0;
  for (const TimedPoint& s : timed.segments[0].samples) closest = std::min(closest, (s.agent - Vec2(1, 0)).norm());
  CHECK(closest >= 1e-3 - 1e-9);
}

TEST_CASE("trajectory: a trajectory that does not follow its plan is told apart", "[manipulation_plan][trajectory]") {
  const TrajectoryParameters p;
  const Plan plan{"t", "hand", 1, 0.0, {transit({{0, 0}, {1, 0}, {1, 1}})}};
  TimedPlan timed = time_plan(plan, p);
  SECTION("a sample off the path") {
    timed.segments[0].samples[3].agent.y() += 0.01;
    CHECK_THAT(*trajectory_mismatch(plan, timed, p), Catch::Contains("segment 0 sample 3: ") &&
                                                         Catch::Contains("mm from the path (at most 1 mm)"));
  }
  SECTION("too fast") {
    for (TimedPoint& s : timed.segments[0].samples) s.t /= 2;
    timed.segments[0].duration_s /= 2;
    timed.duration_s /= 2;
    CHECK_THAT(*trajectory_mismatch(plan, timed, p), Catch::Contains("m/s from the previous sample"));
  }
  SECTION("another plan") {
    const Plan other{"t", "hand", 1, 0.0, {transit({{0, 0}, {1, 0}, {1, 2}})}};
    CHECK_THAT(*trajectory_mismatch(other, timed, p), Catch::Contains("does not end at the segment's last point"));
  }
}
