// Shortening solved plans (planner/plan_shortening.hpp): on a hand-made plan round one wall whose
// shortest paths are worked out by hand, and on a real planner's plans, the shortened plan stays
// valid, never gets longer, keeps its PnP count and ends in the same configuration.
#include "manipulation_plan/clearance.hpp"
#include "manipulation_plan/validator.hpp"
#include "manipulation_plan/polyline.hpp"
#include "planner/plan_shortening.hpp"
#include "planner/segman_planner.hpp"
#include "planner_test_support.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

using namespace segman;

namespace {

NamedBox wall(const std::string& name, double x, double y, double sx, double sy, double r) {
  return NamedBox{name, RoundedBox{Vec2(x, y), Vec2(sx, sy), r}};
}

/// The 4.1 m arena (inner faces at +-1.95) with one wall of 0.2 m x 2.0 m, square corners, at
/// the origin; the agent (r 0.2) at (-1, 0), the goal object (0.3 m square, radius 0.02) at
/// (1.35, 0), the goal at (1.35, -1).
Scene one_wall() {
  Scene scene;
  scene.task = "one-wall";
  scene.walls = {wall("bottom", 0.0, -2.0, 4.1, 0.1, 0.04), wall("right", 2.0, 0.0, 0.1, 4.1, 0.04),
                 wall("top", 0.0, 2.0, 4.1, 0.1, 0.04),     wall("left", -2.0, 0.0, 0.1, 4.1, 0.04),
                 wall("wall", 0.0, 0.0, 0.2, 2.0, 0.0)};
  scene.agent.position = Vec2(-1, 0);
  scene.agent.radius = 0.2;
  scene.bodies = {Body{"obj", Vec2(1.35, 0), {NamedBox{"obj", RoundedBox{Vec2::Zero(), Vec2(0.3, 0.3), 0.02}}}}};
  scene.goal_object = "obj";
  scene.goal.center = Vec2(1.35, -1.0);
  return scene;
}

/// Over the wall in a wide detour, then the object pushed down in a zigzag.
Plan wandering_plan() {
  Plan plan;
  plan.task = "one-wall";
  plan.segments = {
      Segment{Segment::Kind::Transit, "", Vec2::Zero(),
              {{-1, 0}, {-1.5, 1.5}, {0, 1.6}, {0.8, 1.5}, {0.8, 0.3}, {1, 0}}},
      Segment{Segment::Kind::Transfer, "obj", Vec2(0.35, 0), {{1, 0}, {1.1, -0.5}, {1, -1}}},
  };
  return plan;
}

/// Round the wall from (-1, 0) to (1, 0) by hand (tests/motion/shortest_path.cpp), keeping
/// `keep` from it: the agent's centre rounds the wall's top corners (-0.1, 1), (0.1, 1) at
/// R = 0.2 + keep; tangent sqrt(1.81 - R^2) twice, arcs of R (acos(-1 / sqrt(1.81)) -
/// acos(R / sqrt(1.81))) twice (0.987193 rad at keep 0), 0.2 m over the top.
double round_the_wall(double keep) {
  const double R = 0.2 + keep, d = std::sqrt(1.81);
  return 2 * (std::sqrt(1.81 - R * R) + R * (std::acos(-1 / d) - std::acos(R / d))) + 0.2;
}

}  // namespace

TEST_CASE("shortening: a detour round a wall and a zigzag carry become shortest paths",
          "[planner][shortening]") {
  const Scene scene = one_wall();
  Plan plan = wandering_plan();
  REQUIRE(validate_plan(scene, plan).valid);
  const Plan before = plan;
  const ShorteningCounts counts = shorten_plan(scene, plan, {}, Deadline(60.0));
  CHECK(counts.segments == 2);
  CHECK(counts.accepted == 2);
  // The transit rounds the wall at the margin (5 mm), the enclosing polygons' tangents a little
  // outside the arcs: at most 1 mm longer than by hand, and never closer than the margin.
  const double margin = PlanShorteningParameters{}.clearance_m;
  const double transit = path_length(plan.segments[0].agent_path);
  CHECK(transit >= round_the_wall(margin) - 1e-9);
  CHECK(transit <= round_the_wall(margin) + 1e-3);
  CHECK(plan_clearance(scene, plan).walls_m >= margin - 1e-9);
  // The carry is the straight push, 1 m.
  CHECK(plan.segments[1].agent_path.size() == 2);
  CHECK(path_length(plan.segments[1].agent_path) == Approx(1.0));
  CHECK(counts.before_m == Approx(path_length(before.segments[0].agent_path) +
                                  path_length(before.segments[1].agent_path)));
  CHECK(counts.after_m == Approx(transit + 1.0));
  // Same endpoints, grasp and PnP count; still valid.
  for (std::size_t k = 0; k < plan.segments.size(); ++k) {
    CHECK(plan.segments[k].agent_path.front() == before.segments[k].agent_path.front());
    CHECK(plan.segments[k].agent_path.back() == before.segments[k].agent_path.back());
    CHECK(plan.segments[k].offset == before.segments[k].offset);
  }
  CHECK(plan.pnp_count() == before.pnp_count());
  CHECK(validate_plan(scene, plan).valid);
  // A shortest plan stays as it is.
  const Plan shortest = plan;
  const ShorteningCounts again = shorten_plan(scene, plan, {}, Deadline(60.0));
  CHECK(again.accepted == 0);
  for (std::size_t k = 0; k < plan.segments.size(); ++k)
    CHECK(plan.segments[k].agent_path == shortest.segments[k].agent_path);
}

TEST_CASE("shortening: a path closer than it must keep is not taken", "[planner][shortening]") {
  // Inscribed chords of 5 cm sagitta cut the agent's 0.2 m corner arcs 5 cm deep: the exact
  // clearance check refuses the path round the wall (it must keep the planner's own clearance,
  // > 0); the straight carry stays acceptable.
  const Scene scene = one_wall();
  Plan plan = wandering_plan();
  const Plan before = plan;
  PlanShorteningParameters coarse;
  coarse.search = ShortestPathParameters::candidate();
  coarse.search.sag = 0.05;
  const ShorteningCounts counts = shorten_plan(scene, plan, coarse, Deadline(60.0));
  CHECK(counts.shorter == 2);
  CHECK(counts.too_close == 1);
  CHECK(counts.accepted == 1);
  CHECK(plan.segments[0].agent_path == before.segments[0].agent_path);
  CHECK(path_length(plan.segments[1].agent_path) == Approx(1.0));
  CHECK(validate_plan(scene, plan).valid);
}

TEST_CASE("shortening: an expired deadline leaves the plan as it is", "[planner][shortening]") {
  const Scene scene = one_wall();
  Plan plan = wandering_plan();
  const Plan before = plan;
  const Deadline past(1e-9);
  while (!past.expired()) {
  }
  CHECK(shorten_plan(scene, plan, {}, past).accepted == 0);
  for (std::size_t k = 0; k < plan.segments.size(); ++k)
    CHECK(plan.segments[k].agent_path == before.segments[k].agent_path);
}

TEST_CASE("shortening: SeGMan's plans stay valid, never longer, same PnPs and final configuration",
          "[planner][shortening]") {
  // Maze Easy and PCG 1 Hard: their plans went up to 0.40 and 0.53 mm into a wall before the
  // planners' own motions kept a clearance.
  for (const std::string task : {"corner", "wall-easy", "two-blocks", "maze-easy", "pcg-1-hard"}) {
    const Scene scene = test::task(task);
    SegmanPlanner planner;
    for (std::uint64_t seed : {1, 2}) {
      Plan plan = test::solved_plan(planner, scene, seed);
      const Plan before = plan;
      const ShorteningCounts counts = shorten_plan(scene, plan, {}, Deadline(60.0));
      INFO(task << " seed " << seed);
      // A zero or negative distance to a wall is a collision, whatever the validator's tolerance
      // allows: exact and continuous (manipulation_plan/clearance.hpp), the planner's own plan
      // and the shortened one.
      CHECK(plan_clearance(scene, before).walls_m > 0.0);
      CHECK(plan_clearance(scene, plan).walls_m > 0.0);
      const ValidationResult validation = validate_plan(scene, plan);
      INFO(validation.summary);
      CHECK(validation.valid);
      CHECK(plan.pnp_count() == before.pnp_count());
      CHECK(counts.after_m <= counts.before_m);
      REQUIRE(plan.segments.size() == before.segments.size());
      for (std::size_t k = 0; k < plan.segments.size(); ++k) {
        CHECK(path_length(plan.segments[k].agent_path) <=
              path_length(before.segments[k].agent_path) + 1e-12);
        CHECK(plan.segments[k].agent_path.back() == before.segments[k].agent_path.back());
      }
      const auto end_before = configurations_along(scene, before).back();
      const auto end_after = configurations_along(scene, plan).back();
      CHECK(end_after.bodies == end_before.bodies);
    }
  }
}

namespace {

/// one_wall() with the wall reaching the bottom wall (y from -2 to 1) and a block "lid" over it
/// (y from 1 + 2 (0.2 + gap) to 2), the same 0.2 m wide: the only way across is the corridor over
/// the wall, as wide as the agent's disc and `gap` on each side.
Scene lidded_wall(double gap) {
  Scene scene = one_wall();
  scene.walls.back() = wall("wall", 0.0, -0.5, 0.2, 3.0, 0.0);
  const double bottom = 1.0 + 2 * (0.2 + gap);
  scene.walls.push_back(wall("lid", 0.0, (bottom + 2.0) / 2, 0.2, 2.0 - bottom, 0.0));
  scene.bodies.front().position = Vec2(1.5, -1.5);
  return scene;
}

/// The smallest clearance of the plan to the wall named `name` (manipulation_plan/clearance.hpp).
double clearance_to(const Scene& scene, const Plan& plan, const std::string& name) {
  const std::vector<Configuration> along = configurations_along(scene, plan);
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < plan.segments.size(); ++k)
    for (const SegmentObstacle& o : segment_obstacles(scene, along[k], plan.segments[k]))
      if (o.wall && scene.walls[o.index].name == name)
        best = std::min(best, path_clearance(plan.segments[k].agent_path, o.obstacle));
  return best;
}

}  // namespace

TEST_CASE("shortening: round a corner the path keeps the margin, less only in a narrower corridor",
          "[planner][shortening][clearance]") {
  const double margin = 5e-3;
  PlanShorteningParameters parameters;
  parameters.clearance_m = margin;
  SECTION("a wide way round: the margin everywhere") {
    // The shortest path would graze the wall's two top corners; it keeps 5 mm instead.
    const Scene scene = one_wall();
    Plan plan;
    plan.task = scene.task;
    plan.segments = {Segment{Segment::Kind::Transit, "", Vec2::Zero(), {{-1, 0}, {-1.5, 1.5}, {0, 1.6}, {1, 0}}}};
    shorten_plan(scene, plan, parameters, Deadline(60.0));
    CHECK(clearance_to(scene, plan, "wall") == Approx(margin).margin(1e-9));
    CHECK(plan_clearance(scene, plan).walls_m >= margin - 1e-9);
    CHECK(path_length(plan.segments[0].agent_path) <= round_the_wall(margin) + 1e-3);
    CHECK(validate_continuation(scene, scene.initial_configuration(), plan.segments).valid);
  }
  SECTION("a corridor 1 mm wider than the agent on each side: 1 mm there, the margin elsewhere") {
    // 0.2 m + 1 mm above the wall's top, 0.2 m + 1 mm below the lid: narrower than 2 x 5 mm +
    // the agent's disc. The planner's path goes through its middle.
    const double gap = 1e-3;
    const Scene scene = lidded_wall(gap);
    Plan plan;
    plan.task = scene.task;
    const double middle = 1.0 + 0.2 + gap;
    plan.segments = {Segment{Segment::Kind::Transit, "", Vec2::Zero(), {{-1, 0}, {-1, middle}, {1, middle}, {1, 0}}}};
    REQUIRE(clearance_to(scene, plan, "wall") == Approx(gap).margin(1e-9));
    REQUIRE(clearance_to(scene, plan, "lid") == Approx(gap).margin(1e-9));
    const double before = path_length(plan.segments[0].agent_path);
    const ShorteningCounts counts = shorten_plan(scene, plan, parameters, Deadline(60.0));
    CHECK(counts.accepted == 1);
    const double after = path_length(plan.segments[0].agent_path);
    CHECK(after < before - 0.5);
    // The corridor's two sides keep the planner's 1 mm; every other wall the margin.
    CHECK(clearance_to(scene, plan, "wall") >= gap - 1e-9);
    CHECK(clearance_to(scene, plan, "lid") >= gap - 1e-9);
    for (const std::string other : {"bottom", "right", "top", "left"}) CHECK(clearance_to(scene, plan, other) >= margin - 1e-9);
    CHECK(validate_continuation(scene, scene.initial_configuration(), plan.segments).valid);
  }
}

TEST_CASE("shortening: a path through a pinch between two corners is pulled taut",
          "[planner][shortening][clearance]") {
  // Two walls with sharp corners facing each other across x = 0: `low` fills x < 0, y < 0 (its
  // corner at the origin), `high` fills x > 0, y > h = 2 (0.2 + 1 mm) (its corner at (0, h)). The
  // agent (r 0.2) crosses from the upper left to the lower right only through the pinch between
  // the corners, where its centre (0, 0.201) keeps 1 mm from both. The planner's path keeps
  // exactly that 1 mm from each there, so the two obstacles grown by what they must keep touch at
  // that point and no polygon path passes: the shortening pulls the planner's own path taut.
  const double gap = 1e-3, r = 0.2, h = 2 * (r + gap);
  Scene scene = one_wall();
  scene.walls.back() = wall("low", -0.975, -0.975, 1.95, 1.95, 0.0);
  scene.walls.push_back(wall("high", 0.975, (h + 1.95) / 2, 1.95, 1.95 - h, 0.0));
  Plan plan;
  plan.task = scene.task;
  const double y = r + gap;
  const Vec2 start(-1, 1), pinch(0, y), end(1, -1);
  plan.segments = {Segment{Segment::Kind::Transit, "", Vec2::Zero(),
                           {start, {-1.2, 1.6}, {-0.5, 0.9}, {-0.3, y}, pinch, {0.3, y}, {0.6, -0.9}, {1.2, -1.6}, end}}};
  scene.agent.position = start;
  REQUIRE(validate_continuation(scene, scene.initial_configuration(), plan.segments).valid);
  REQUIRE(clearance_to(scene, plan, "low") == Approx(gap).margin(1e-9));
  REQUIRE(clearance_to(scene, plan, "high") == Approx(gap).margin(1e-9));
  const double before = path_length(plan.segments[0].agent_path);
  PlanShorteningParameters parameters;
  const ShorteningCounts counts = shorten_plan(scene, plan, parameters, Deadline(60.0));
  CHECK(counts.accepted == 1);
  const double after = path_length(plan.segments[0].agent_path);
  // The shortest way keeping 1 mm from both passes the pinch level: a tangent from the start to
  // the circle of radius R = 0.201 round `high`'s corner, its arc down to the pinch (its lowest
  // point), the arc of the same radius round `low`'s corner on to the tangent to the end.
  const double R = r + gap;
  const auto wrap = [&](const Vec2& from, const Vec2& centre, double pinch_angle) {
    const Vec2 d = from - centre;
    // Both ways wrap counter-clockwise from the far point's side, seen from the circle's centre.
    const double tangent_angle = std::atan2(d.y(), d.x()) + std::acos(R / d.norm());
    return std::sqrt(d.squaredNorm() - R * R) + R * std::abs(std::remainder(pinch_angle - tangent_angle, 2 * M_PI));
  };
  const double shortest = wrap(start, Vec2(0, h), -M_PI / 2) + wrap(end, Vec2::Zero(), M_PI / 2);
  CHECK(shortest == Approx(2.87722).margin(1e-4));
  CHECK(after < before - 1.0);
  CHECK(after >= shortest - 1e-6);
  CHECK(after <= shortest + 2e-3);
  CHECK(clearance_to(scene, plan, "low") >= gap - 1e-9);
  CHECK(clearance_to(scene, plan, "high") >= gap - 1e-9);
  CHECK(validate_continuation(scene, scene.initial_configuration(), plan.segments).valid);
}
