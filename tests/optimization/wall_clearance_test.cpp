// The optimizer's motions keep a positive distance to walls (KomoParameters::wall_clearance): the
// dense check finds, exactly along an edge, where a motion comes closer to a wall than that,
// also between its samples and within its penetration tolerance. (A whole carry that keeps it:
// pick_and_place_test.cpp, round the divider's end.)
#include "optimization/clearance.hpp"
#include "scene/scene_json.hpp"
#include "world/world.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <string>

using namespace segman;

namespace {

/// tests/data/scene/wall-corner-clearance.json: one block, x in [-1, 1], y in [-1, 0], with a
/// sharp top-right corner at (1, 0); the agent's radius is 0.2.
Scene corner_block() {
  return load_scene(std::string(SEGMAN_TEST_DATA_DIR) + "/scene/wall-corner-clearance.json");
}

/// The edge of the line x + y = 1 + sqrt(2) (0.2 + gap) from x = 0.6 to x = 1.6: the agent's
/// disc on it comes closest to the corner (1, 0), `gap` away, at the foot of the perpendicular
/// from the corner, x = 1 + (0.2 + gap) / sqrt(2); everywhere else it is farther from the block
/// (left of the corner at least c - 1 = 0.28 m above its top face).
std::vector<Vec2> edge_past_corner(double gap) {
  const double c = 1.0 + std::sqrt(2.0) * (0.2 + gap);
  return {Vec2(0.6, c - 0.6), Vec2(1.6, c - 1.6)};
}

}  // namespace

TEST_CASE("the dense check finds an edge passing a wall corner closer than the wall clearance",
          "[optimization][clearance]") {
  const World world(corner_block());
  const MovingShape agent = MovingShape::agent(0.2);
  for (const double gap : {5e-4, -3e-4}) {
    INFO("gap " << gap);
    const std::vector<Vec2> edge = edge_past_corner(gap);
    // Sampled every 5 mm with 0.5 mm of penetration tolerance, the edge passes: a 0.5 mm gap is
    // no penetration, a 0.3 mm one is within the tolerance.
    CHECK(find_penetrations(world, agent, edge, 0, 1, 5e-3, 5e-4).empty());
    // Asked to keep 1 mm from walls, the exact check reports it at its closest point.
    const std::vector<PenetrationSite> sites = find_penetrations(world, agent, edge, 0, 1, 5e-3, 5e-4, 1e-3);
    REQUIRE(sites.size() == 1u);
    CHECK(sites[0].edge == 0);
    const double foot_x = 1.0 + (0.2 + gap) / std::sqrt(2.0);
    CHECK(sites[0].s == Approx(foot_x - 0.6).margin(1e-6));
  }
  // A clearance the edge keeps is no site: 0.5 mm >= 0.4 mm.
  CHECK(find_penetrations(world, agent, edge_past_corner(5e-4), 0, 1, 5e-3, 5e-4, 4e-4).empty());
}

TEST_CASE("a motion that starts closer to a wall than the wall clearance keeps its start's distance",
          "[optimization][clearance]") {
  const World world(corner_block());
  const MovingShape agent = MovingShape::agent(0.2);
  // Starting 0.5 mm from the corner (on the foot of edge_past_corner(5e-4)), moving away along the
  // diagonal: its distance only grows, so it keeps what its start had.
  const Vec2 foot = Vec2(1.0, 0.0) + (0.2005 / std::sqrt(2.0)) * Vec2(1.0, 1.0);
  CHECK(find_penetrations(world, agent, {foot, foot + Vec2(0.3, 0.3)}, 0, 1, 5e-3, 5e-4, 1e-3).empty());
  // Moving along the block's top face at the start's height keeps 0.5 mm from it all the way:
  // no closer than the start.
  const Vec2 on_top(0.5, 0.2005);
  CHECK(find_penetrations(world, agent, {on_top, Vec2(-0.5, 0.2005)}, 0, 1, 5e-3, 5e-4, 1e-3).empty());
  // Sinking towards the face from there is closer than the start: reported at the edge's end.
  const std::vector<PenetrationSite> sites =
      find_penetrations(world, agent, {on_top, Vec2(-0.5, 0.2002)}, 0, 1, 5e-3, 5e-4, 1e-3);
  REQUIRE(sites.size() == 1u);
  CHECK(sites[0].s == Approx(1.0).margin(1e-6));
}
