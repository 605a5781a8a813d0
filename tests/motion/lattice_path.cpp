// The lattice fallback of the Bi-RRT (lattice_path.hpp): it threads a band a few centimetres wide
// and metres long, an L-shaped one, whose path must turn; its path obeys the free space between
// its points; it proves a closed band has no path by exhausting it; plan_path falls back to it;
// the coarse disproof rejects closed passages and never an open one.
#include "motion/bi_rrt.hpp"
#include "motion/lattice_path.hpp"
#include "motion_scenes.hpp"
#include "world/world.hpp"

#include <catch2/catch.hpp>

#include <cmath>

using namespace segman;

namespace {

/// A 4 m x 4 m floor whose free part is an L of band half-width `half`: along y = 0 from
/// x = -1.9 to x = 1.8, then up x = 1.8 to y = 1.9, optionally cut by a wall at x = 0.
class LBand final : public FreeSpace {
 public:
  LBand(double half, bool cut) : FreeSpace(Vec2(-2, -2), Vec2(2, 2)), half_(half), cut_(cut) {}
  bool is_free(const Vec2& q, double margin, double tolerance) const override {
    const double h = half_ - margin + tolerance;
    const bool along = std::abs(q.y()) <= h && q.x() >= -1.9 && q.x() <= 1.8 + h;
    const bool up = std::abs(q.x() - 1.8) <= h && q.y() >= -h && q.y() <= 1.9;
    const bool wall = cut_ && std::abs(q.x()) <= 0.05 + margin;
    return (along || up) && !wall;
  }

 private:
  double half_;
  bool cut_;
};

}  // namespace

TEST_CASE("lattice path: threads a 3 cm band 5.6 m long round a turn", "[motion][lattice]") {
  const LBand band(0.015, false);
  RrtParameters params;
  const Vec2 start(-1.9, 0.0), goal(1.8, 1.9);
  const LatticePath path = plan_lattice_path(band, start, goal, params);
  REQUIRE(path.found);
  REQUIRE(path.waypoints.size() >= 2);
  CHECK((path.waypoints.front() - start).norm() < 1e-9);
  CHECK((path.waypoints.back() - goal).norm() < 1e-9);
  // Shortcut but still round the corner: about 3.7 m + 1.9 m, never shorter than that.
  double length = 0.0;
  for (std::size_t i = 1; i < path.waypoints.size(); ++i) {
    const double step = (path.waypoints[i] - path.waypoints[i - 1]).norm();
    CHECK(step <= params.range + 1e-9);
    length += step;
    // Free between the points too, at a tenth of the motion resolution.
    const int n = static_cast<int>(std::ceil(step / (0.1 * params.motion_resolution)));
    for (int k = 0; k <= n; ++k) {
      const Vec2 q = path.waypoints[i - 1] + (path.waypoints[i] - path.waypoints[i - 1]) * k / n;
      INFO("at (" << q.x() << ", " << q.y() << ")");
      REQUIRE(band.is_free(q, 0.0, 0.0));
    }
  }
  CHECK(length >= 3.7 + 1.9 - 0.05);
  CHECK(length <= 3.7 + 1.9 + 0.1);
}

TEST_CASE("lattice path: a band cut by a wall has none, and the search says it exhausted it",
          "[motion][lattice]") {
  const LBand band(0.015, true);
  const LatticePath path = plan_lattice_path(band, Vec2(-1.9, 0.0), Vec2(1.8, 1.9), RrtParameters{});
  CHECK_FALSE(path.found);
  CHECK(path.exhausted);
  CHECK(path.waypoints.empty());
  CHECK(path.expanded > 0);
}

TEST_CASE("lattice path: the point cap ends the search without claiming exhaustion",
          "[motion][lattice]") {
  const LBand band(0.015, false);
  RrtParameters params;
  params.lattice_max_points = 50;
  const LatticePath path = plan_lattice_path(band, Vec2(-1.9, 0.0), Vec2(1.8, 1.9), params);
  CHECK_FALSE(path.found);
  CHECK_FALSE(path.exhausted);
  CHECK(path.expanded <= 50);
}

TEST_CASE("plan_path: where the Bi-RRT's sample cap ends every try, the lattice finds the path",
          "[motion][lattice]") {
  const LBand band(0.015, false);
  RrtParameters params;
  params.tries = 1;
  params.max_samples_per_try = 200;  // far too few for RRTConnect to thread 5.6 m of 3 cm band
  params.seed = 7;
  const PathResult result = plan_path(band, Vec2(-1.9, 0.0), Vec2(1.8, 1.9), params);
  CHECK(result.found);
  CHECK(result.lattice);
  CHECK(result.lattice_expanded > 0);
  params.lattice_fallback = false;
  CHECK_FALSE(plan_path(band, Vec2(-1.9, 0.0), Vec2(1.8, 1.9), params).found);
}

TEST_CASE("plan_path: lattice first decides without a try where the lattice finds the path, and "
          "tries where it does not", "[motion][lattice]") {
  RrtParameters params;
  params.tries = 1;
  params.max_samples_per_try = 200;
  params.seed = 7;
  params.lattice_first = true;
  SECTION("the band: the lattice's path, no sample drawn") {
    const PathResult result = plan_path(LBand(0.015, false), Vec2(-1.9, 0.0), Vec2(1.8, 1.9), params);
    CHECK(result.found);
    CHECK(result.lattice);
    CHECK(result.tries == 0);
    CHECK(result.samples == 0);
  }
  SECTION("an open floor the lattice search may not cross: the try finds it") {
    // A 3.8 m straight line in a free floor: more than 50 lattice points, one RRTConnect step
    // of each tree.
    const LBand open(2.0, false);
    params.lattice_max_points = 50;
    params.max_samples_per_try = 10000;
    const PathResult result = plan_path(open, Vec2(-1.9, 0.0), Vec2(1.8, 1.5), params);
    CHECK(result.found);
    CHECK_FALSE(result.lattice);
    CHECK(result.tries == 1);
    CHECK(result.lattice_expanded > 0);
  }
}

TEST_CASE("the caller's stop condition ends the Bi-RRT tries and the lattice search",
          "[motion][lattice][deadline]") {
  const LBand band(0.015, false);
  const Vec2 start(-1.9, 0.0), goal(1.8, 1.9);
  RrtParameters params;
  params.tries = 3;
  params.max_samples_per_try = 200;  // every try fails: without a stop the lattice finds the path
  params.seed = 7;
  SECTION("already expired: no try, no lattice") {
    params.stop = [] { return true; };
    const PathResult result = plan_path(band, start, goal, params);
    CHECK_FALSE(result.found);
    CHECK(result.status == PathResult::Status::NoPathWithinBudget);
    CHECK(result.tries == 0);
    CHECK(result.samples == 0);
    CHECK(result.lattice_expanded == 0);
  }
  SECTION("expiring during the lattice search: it stops there, unfound and not exhausted") {
    long polls = 0;
    params.stop = [&polls] { return ++polls > 100; };
    const LatticePath lattice = plan_lattice_path(band, start, goal, params);
    CHECK_FALSE(lattice.found);
    CHECK_FALSE(lattice.exhausted);
    CHECK(lattice.expanded == 100);
  }
  SECTION("never firing: the same path as without a stop condition") {
    const PathResult without = plan_path(band, start, goal, params);
    params.stop = [] { return false; };
    const PathResult with = plan_path(band, start, goal, params);
    REQUIRE(without.found);
    CHECK(with.waypoints == without.waypoints);
    CHECK(with.samples == without.samples);
  }
}

// ---- The path disproof (lattice_disproves_path): cheap "no path" proofs that never reject a
// path the Bi-RRT or the lattice fallback could find.

TEST_CASE("path disproof: an open 3 cm band is never disproved, a cut one is",
          "[motion][lattice][disproof]") {
  RrtParameters params;  // disproof_cell 4 cm: wider than the band itself
  const Vec2 start(-1.9, 0.0), goal(1.8, 1.9);
  const PathDisproof open = lattice_disproves_path(LBand(0.015, false), start, goal, params);
  CHECK_FALSE(open.disproved);
  CHECK(open.checked > 0);
  const PathDisproof cut = lattice_disproves_path(LBand(0.015, true), start, goal, params);
  CHECK(cut.disproved);
  // Exhausting the left part of the band costs far fewer tests than the 101 x 101 lattice.
  CHECK(cut.checked < 2000);
}

TEST_CASE("path disproof: the agent through gaps 1 mm and 5 cm wider than it, and 10 cm narrower",
          "[motion][lattice][disproof]") {
  // The divider of blocked_corridor leaves a passage at the top; obj1 (0.6 m tall) narrows it to
  // `gap` below the top wall's inner face (y = 1.95). Agent r = 0.2.
  Scene scene = test::blocked_corridor();
  const auto narrow_to = [&scene](double gap) { scene.bodies[1].position.y() = 1.65 - gap; };
  const Vec2 start(-1.0, 0.0), goal(1.0, 0.0);
  RrtParameters params;
  params.seed = 3;
  SECTION("0.401 m: a continuous path exists, so no disproof") {
    narrow_to(0.401);
    const World world(scene);
    CHECK_FALSE(lattice_disproves_path(AgentFreeSpace(world, 0), start, goal, params).disproved);
  }
  SECTION("0.45 m: the planner's path, not disproved") {
    narrow_to(0.45);
    const World world(scene);
    const PathResult path = plan_agent_path(world, start, goal, 0, params);
    CHECK(path.found);
    CHECK_FALSE(path.disproved);
  }
  SECTION("0.3 m: disproved, after one Bi-RRT try and without the fallback lattice") {
    narrow_to(0.3);
    const World world(scene);
    CHECK(lattice_disproves_path(AgentFreeSpace(world, 0), start, goal, params).disproved);
    const PathResult path = plan_agent_path(world, start, goal, 0, params);
    CHECK_FALSE(path.found);
    CHECK(path.disproved);
    CHECK(path.tries == 0);
    CHECK(path.lattice_expanded == 0);
    params.disproof_first = false;
    const PathResult full = plan_agent_path(world, start, goal, 0, params);
    CHECK_FALSE(full.found);
    CHECK_FALSE(full.disproved);
    CHECK(full.tries == 3);
    CHECK(full.lattice_expanded > 0);
  }
}

TEST_CASE("path disproof: the object's own footprint near its goal keeps a path open",
          "[motion][lattice][disproof]") {
  // empty_arena: obj 0.3 x 0.3 at (1.5, -1.5), agent r = 0.2, so the inflated footprint is
  // 0.36 m (0.9 agent diameters). A goal 0.155 m below the top wall's inner face: only the
  // object's own footprint fits there, inside the zone around the goal.
  const Scene scene = test::empty_arena();
  const World world(scene);
  const Vec2 goal(1.0, 1.795);
  const ObjectFreeSpace space(world, 0, goal, {}, RrtParameters{});
  REQUIRE(space.is_free(goal));
  CHECK_FALSE(lattice_disproves_path(space, Vec2(1.5, -1.5), goal, RrtParameters{}).disproved);
  CHECK(plan_object_path(world, 0, goal, {}, RrtParameters{}).found);
}

TEST_CASE("path disproof: where it proves nothing, the same path as without it",
          "[motion][lattice][disproof]") {
  const LBand band(0.015, false);
  RrtParameters params;
  params.max_samples_per_try = 200;  // every try fails; the fallback lattice finds the path
  params.seed = 11;
  const PathResult with = plan_path(band, Vec2(-1.9, 0.0), Vec2(1.8, 1.9), params);
  params.disproof_first = false;
  const PathResult without = plan_path(band, Vec2(-1.9, 0.0), Vec2(1.8, 1.9), params);
  REQUIRE(with.found);
  CHECK_FALSE(with.disproved);
  CHECK(with.waypoints == without.waypoints);
  CHECK(with.tries == without.tries);
}

TEST_CASE("lattice path: leaves an agent left on the box it placed beside a wall",
          "[motion][lattice]") {
  // Phase I's way-back check as it met a tight maze (scenes/tight/maze-000 at seed 1): a corridor
  // 0.3 m wide (faces x = -0.75 and -0.45, y 0.75..1.65) for the agent (r = 0.135), which sits on
  // the top face (y = 0.667) of the box it just placed below the corridor's mouth, 6.3 mm from
  // the right face. With the check's 1 cm interior margin the free band is x in [-0.605, -0.595]
  // and holds the lattice column x = -0.60; but every lattice point within one cell of the start
  // has a grown midpoint on its edge that fails by a millimetre, so the search never left the
  // start (1 point expanded), although the agent moves off freely. The start's edges keep the
  // contact-exit rule instead (the true shape within the endpoint tolerance, no wall entered
  // beyond a motion resolution of the start).
  Scene scene = test::empty_arena();
  scene.agent.radius = 0.135;
  scene.walls.push_back(test::wall_box("left", -0.9, 0.6, 0.3, 2.1, 0.0));
  scene.walls.push_back(test::wall_box("right", -0.3, 1.2, 0.3, 0.9, 0.0));
  scene.bodies.push_back(test::box_body("placed", -0.55, 0.577, 0.18, 0.18));
  const World world(scene);
  const Vec2 start(-0.5913, 0.8021), goal(-0.6, 1.8);
  REQUIRE(world.disc_body_distance(start, 0.135, 1).distance == Approx(0.0001).margin(1e-5));

  RrtParameters params;
  params.motion_resolution = 0.02;  // Phase I's way-back check (SegmanParameters::trap_clearance)
  const AgentFreeSpace space(world, 0);
  const LatticePath found = plan_lattice_path(space, start, goal, params);
  REQUIRE(found.found);
  CHECK(found.waypoints.front() == start);
  CHECK(found.waypoints.back() == goal);
  for (std::size_t i = 1; i < found.waypoints.size(); ++i) {
    const Vec2 a = found.waypoints[i - 1], b = found.waypoints[i];
    const int n = static_cast<int>(std::ceil((b - a).norm() / 1e-4));
    for (int k = 0; k <= n; ++k)
      REQUIRE_FALSE(world.disc_collides(a + (b - a) * k / n, 0.135, 0, params.endpoint_tolerance));
  }

  // Without the contact-exit rule (no contact exits at all) the search stays at the start.
  params.contact_exit_length = 0.0;
  const LatticePath stuck = plan_lattice_path(space, start, goal, params);
  CHECK_FALSE(stuck.found);
  CHECK(stuck.exhausted);
  CHECK(stuck.expanded == 1);
}
