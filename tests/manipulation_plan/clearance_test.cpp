// The exact continuous clearance of plans (manipulation_plan/clearance.hpp): single edges against
// rounded boxes worked out by hand (and against dense sampling), the hand-made Corner plan whose
// clearances corner_plans.hpp derives, and the contact rule (the agent touching the body it
// grasps or releases is contact; pressing into it on the way is not).
#include "corner_plans.hpp"
#include "manipulation_plan/clearance.hpp"
#include "manipulation_plan/validator.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

using namespace segman;
using namespace segman::test;

TEST_CASE("clearance: an edge against a box, beside it, through it and past a rounded corner",
          "[manipulation_plan][clearance]") {
  const RoundedBox square{Vec2::Zero(), Vec2(2, 2), 0.0};
  // Parallel to the top face, 0.5 above it.
  CHECK(segment_clearance(Vec2(-3, 1.5), Vec2(3, 1.5), square) == Approx(0.5).margin(1e-12));
  // Through the box, 0.5 below its top face: the depth is 0.5 (to the top face).
  CHECK(segment_clearance(Vec2(-3, 0.5), Vec2(3, 0.5), square) == Approx(-0.5).margin(1e-12));
  // Through its centre: as deep as the box is half wide.
  CHECK(segment_clearance(Vec2(-3, 0), Vec2(3, 0), square) == Approx(-1.0).margin(1e-12));
  // Diagonally through it, corner to corner: the centre again, depth 1.
  CHECK(segment_clearance(Vec2(-2, -2), Vec2(2, 2), square) == Approx(-1.0).margin(1e-12));
  // Past a rounded corner: core corner (0.5, 0.5), radius 0.5; the line x + y = 2 passes the
  // core corner at 1 / sqrt(2), so the gap is 1 / sqrt(2) - 0.5.
  const RoundedBox rounded{Vec2::Zero(), Vec2(2, 2), 0.5};
  CHECK(segment_clearance(Vec2(2, 0), Vec2(0, 2), rounded) == Approx(std::sqrt(0.5) - 0.5).margin(1e-12));
  // An edge ending before the box: its endpoint is the closest point.
  CHECK(segment_clearance(Vec2(-3, 0), Vec2(-1.25, 0), rounded) == Approx(0.25).margin(1e-12));
  // One point.
  CHECK(segment_clearance(Vec2(0, 3), Vec2(0, 3), rounded) == Approx(2.0).margin(1e-12));
}

TEST_CASE("clearance: a path already inside a box still finds its deepest edge", "[manipulation_plan][clearance]") {
  // The first edge ends 1 mm inside the unit square's top face, the second 2 mm: the smallest is
  // the second's, though the first one's minimum is negative and its bounding box touches the box.
  const RoundedBox square{Vec2::Zero(), Vec2(2, 2), 0.1};
  const std::vector<Vec2> path{{0, 2}, {0, 0.999}, {0.001, 0.998}};
  CHECK(path_clearance(path, square) == Approx(-0.002).margin(1e-12));
  CHECK(path_clearance(path, square, 0.005) == Approx(-0.002).margin(1e-12));
}

TEST_CASE("clearance: the exact minimum is never above a dense sampling of the edge",
          "[manipulation_plan][clearance]") {
  const RoundedBox boxes[] = {{Vec2(0.1, -0.2), Vec2(0.6, 0.3), 0.1}, {Vec2(0, 0), Vec2(0.4, 0.4), 0.2},
                              {Vec2(-0.3, 0.2), Vec2(1.0, 0.2), 0.0}};
  const Vec2 ends[][2] = {{{-1, -1}, {1, 0.7}},   {{-0.5, 0.4}, {0.7, -0.6}}, {{0.9, 0.9}, {-0.9, 0.1}},
                          {{-1, 0.21}, {1, 0.19}}, {{0.05, -1}, {0.05, 1}}};
  for (const RoundedBox& box : boxes)
    for (const auto& e : ends) {
      const double exact = segment_clearance(e[0], e[1], box);
      double sampled = std::numeric_limits<double>::infinity();
      for (int k = 0; k <= 20000; ++k) sampled = std::min(sampled, signed_distance(e[0] + (e[1] - e[0]) * (k / 20000.0), box));
      CHECK(exact <= sampled + 1e-12);
      CHECK(exact == Approx(sampled).margin(2e-4));  // 1e-4 m apart samples, 1-Lipschitz
    }
}

TEST_CASE("clearance: turned boxes, polygons and segment cores, exact against a dense sampling",
          "[manipulation_plan][clearance][planar]") {
  const double pi = std::acos(-1.0);
  const std::vector<RoundedBox> shapes{
      {Vec2(0.1, -0.2), Vec2(0.6, 0.3), 0.05, 0.3},
      {Vec2(0, 0), Vec2(0.4, 0.4), 0.0, pi / 4},
      {Vec2(-0.2, 0.1), Vec2(1.0, 0.2), 0.1, -1.1},  // core 0.8 x 0: a segment grown by 0.1
      {Vec2(0.2, 0.0), Vec2::Zero(), 0.02, 0.4, ShapeKind::Polygon,
       {Vec2(-0.3, -0.2), Vec2(0.4, -0.1), Vec2(0.1, 0.35)}},
      {Vec2(-0.1, 0.2), Vec2::Zero(), 0.0, -0.2, ShapeKind::Polygon,
       {Vec2(-0.2, -0.2), Vec2(0.1, -0.3), Vec2(0.35, 0.0), Vec2(0.2, 0.3), Vec2(-0.25, 0.15)}}};
  const Vec2 ends[][2] = {{{-1, -1}, {1, 0.7}},   {{-0.5, 0.4}, {0.7, -0.6}}, {{0.9, 0.9}, {-0.9, 0.1}},
                          {{-1, 0.21}, {1, 0.19}}, {{0.05, -1}, {0.05, 1}},    {{0.6, 0.6}, {0.9, 0.2}},
                          {{0.0, 0.0}, {0.01, 0.0}}, {{-0.9, -0.7}, {-0.9, -0.7}}};
  for (const RoundedBox& shape : shapes)
    for (const auto& e : ends) {
      const double exact = segment_clearance(e[0], e[1], shape);
      double sampled = std::numeric_limits<double>::infinity();
      for (int k = 0; k <= 20000; ++k)
        sampled = std::min(sampled, signed_distance(e[0] + (e[1] - e[0]) * (k / 20000.0), shape));
      INFO("shape at (" << shape.center.x() << ", " << shape.center.y() << "), segment from ("
                        << e[0].x() << ", " << e[0].y() << ")");
      CHECK(exact <= sampled + 1e-12);
      CHECK(exact == Approx(sampled).margin(2e-4));  // samples at most 1.4e-4 m apart, 1-Lipschitz
    }
  // By hand: the 45-degree diamond |x| + |y| <= 0.2 sqrt 2, crossed along y = 0: deepest at the
  // centre, 0.2 below its faces; passed at y = 0.5: 0.5 - 0.2 sqrt 2 above its top vertex.
  CHECK(segment_clearance(Vec2(-1, 0), Vec2(1, 0), shapes[1]) == Approx(-0.2).margin(1e-12));
  CHECK(segment_clearance(Vec2(-1, 0.5), Vec2(1, 0.5), shapes[1]) ==
        Approx(0.5 - 0.2 * std::sqrt(2.0)).margin(1e-12));
}

TEST_CASE("clearance: the hand-made Corner plan, with its grasp and release contacts",
          "[manipulation_plan][clearance]") {
  const Scene scene = corner_scene();
  const Plan plan = valid_corner_plan();
  const PlanClearance c = plan_clearance(scene, plan);
  // The agent at (1.6, -1.25) is 1.95 - 1.6 - 0.2 = 0.15 m from the wall at x = 2 ('outwall_back', segment 0 first);
  // the carried object keeps 0.2 m. No other body: no body clearance.
  CHECK(c.walls_m == Approx(0.15).margin(1e-9));
  CHECK(c.walls_segment == 0);
  CHECK(c.walls_pair == "agent, wall 'outwall_back'");
  CHECK(std::isinf(c.bodies_m));
  // Segment 0 ends at the grasp of obj; segment 2 starts at its release and ends at its
  // regrasp (one agent-obj pair).
  CHECK(c.contacts == 2);
  // The validator reports it.
  const ValidationResult v = validate_plan(scene, plan);
  REQUIRE(v.valid);
  REQUIRE(v.clearance);
  CHECK(v.summary.find("clearance: walls 150 mm, bodies none near, 2 contacts") != std::string::npos);
  CHECK(v.summary.find("grazing") == std::string::npos);
}

TEST_CASE("clearance: pressing into the body before its grasp is no contact", "[manipulation_plan][clearance]") {
  const Scene scene = corner_scene();
  Plan plan = valid_corner_plan();
  // On the way down, the agent dips 0.5 mm into obj's top face before backing out to touch it.
  plan.segments[0].agent_path = {{0.0, 0.0}, {1.6, -1.0}, {1.6, -1.2505}, {1.6, -1.25}};
  const PlanClearance c = plan_clearance(scene, plan);
  CHECK(c.contacts == 1);
  CHECK(c.bodies_m == Approx(-5e-4).margin(1e-9));
  CHECK(c.bodies_segment == 0);
  CHECK(c.bodies_pair == "agent, body 'obj'");
  const ValidationResult v = validate_plan(scene, plan);
  REQUIRE(v.valid);  // within the validator's 1 mm
  CHECK(v.summary.find("penetrating within tolerance (segment 0, agent, body 'obj')") != std::string::npos);
}

TEST_CASE("clearance: a path touching a wall is grazing", "[manipulation_plan][clearance]") {
  const Scene scene = corner_scene();
  Plan plan = valid_corner_plan();
  // Segment 0 passes (1.74995, -1.0): the agent's disc comes 0.05 mm from the wall at x = 2 (inner face 1.95).
  plan.segments[0].agent_path = {{0.0, 0.0}, {1.74995, -1.0}, {1.6, -1.25}};
  const PlanClearance c = plan_clearance(scene, plan);
  CHECK(c.walls_m == Approx(5e-5).margin(1e-9));
  const ValidationResult v = validate_plan(scene, plan);
  REQUIRE(v.valid);
  CHECK(v.summary.find("; grazing (segment 0, agent, wall 'outwall_back')") != std::string::npos);
}
