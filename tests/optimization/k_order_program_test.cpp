// The k-order program against hand-solved quadratics, and the clearance constraint's value and
// analytic gradient against the geometry and finite differences.
#include "optimization/clearance.hpp"
#include "optimization/k_order_program.hpp"
#include "manipulation_plan/polyline.hpp"
#include "optimization_scenes.hpp"
#include "world/world.hpp"

#include <catch2/catch.hpp>

using namespace segman;

TEST_CASE("soft target: the optimum of the k = 2 cost solved by hand", "[optimization][komo]") {
  // T = 2, x_0 = 0, soft target x_2 - x_0 = (1, 0) with weight 10, control weights 0.1:
  //   f = .01 x1^2 + .01 (x2 - 2 x1)^2 + .01 x1^2 + .01 (x2 - x1)^2 + 100 (x2 - 1)^2
  // (acceleration with x_{-1} = x_0, then velocity). df/dx1 = 0 gives x1 = 3/7 x2, and
  // df/dx2 = 0 then x2 = 200 / (200 + .04 - .18 / 7).
  const World world(test::corner());
  const KomoParameters params = test::with_solver(SEGMAN_EACH_SOLVER);
  KOrderProgram program(world, params, 2);
  program.add_relative_target(2, 0, Vec2(1.0, 0.0), false, 10.0);
  std::vector<Vec2> x = {Vec2::Zero(), Vec2(0.3, 0.2), Vec2(-0.5, 0.4)};
  const KOrderProgram::Outcome outcome = program.optimize(x);
  const double x2 = 200.0 / (200.0 + 0.04 - 0.18 / 7.0);
  CHECK(x[0] == Vec2::Zero());
  CHECK(x[2].x() == Approx(x2).epsilon(1e-6));
  CHECK(x[1].x() == Approx(3.0 / 7.0 * x2).epsilon(1e-6));
  CHECK(x[1].y() == Approx(0.0).margin(1e-6));
  CHECK(x[2].y() == Approx(0.0).margin(1e-6));
  // Preconditioned by the Cholesky factor (SLSQP), or by Newton steps on the exact Hessian (the
  // augmented Lagrangian), a pure quadratic is solved in a couple of evaluations.
  CHECK(outcome.evaluations <= 5);
}

TEST_CASE("hard target with fixed start: evenly spaced straight steps", "[optimization][komo]") {
  // Velocity and acceleration costs with x_T - x_0 = (0.6, -0.3) as an equality: by symmetry
  // of the order-1 term the steps are as even as the at-rest start allows, and the end is exact.
  const World world(test::corner());
  const KomoParameters params = test::with_solver(SEGMAN_EACH_SOLVER);
  KOrderProgram program(world, params, 6);
  program.add_relative_target(6, 0, Vec2(0.6, -0.3), true);
  std::vector<Vec2> x(7, Vec2(-0.5, 0.5));
  x[0] = Vec2(-0.5, 0.5);
  program.optimize(x);
  CHECK((x[6] - Vec2(0.1, 0.2)).norm() < 1e-6);
  for (int t = 1; t <= 6; ++t) {
    // Every step lies on the segment from x_0 to x_T and moves forward.
    const Vec2 along = (x[t] - x[0]);
    CHECK(std::abs(along.x() * -0.3 - along.y() * 0.6) < 1e-6);
    CHECK((x[t] - x[0]).norm() > (x[t - 1] - x[0]).norm());
  }
}

TEST_CASE("clearance is the distance minus the margin, with the normal as gradient",
          "[optimization][komo]") {
  const World world(test::corner());
  KomoParameters params;
  ClearanceModel clearance(world, params);
  const MovingShape agent = MovingShape::agent(0.2);
  // Agent at (0, -1.65): its disc reaches y = -1.85, 0.1 m above the bottom wall's face -1.95.
  ClearanceModel::Gradient g;
  const double slack = clearance.evaluate(agent, Vec2(0.0, -1.65), Vec2::Zero(), -1, &g);
  CHECK(slack == Approx(0.1 - params.collision_margin).margin(1e-6));
  // The out-of-range term weighs exp(-beta (range - 0.098)) ~ 3e-5 against the wall's.
  CHECK((g.point - Vec2(0.0, 1.0)).norm() < 1e-4);
  // Nothing within range: the slack saturates at the range with zero gradient.
  CHECK(clearance.evaluate(agent, Vec2(0.0, 0.0), Vec2::Zero(), -1, &g) ==
        Approx(params.proximity_range));
  CHECK(g.point.norm() < 1e-12);
}

TEST_CASE("soft-min clearance is conservative and its gradient matches finite differences",
          "[optimization][komo]") {
  const Scene scene = test::corner();
  const World world(scene);
  KomoParameters params;
  ClearanceModel clearance(world, params);
  const int obj = scene.goal_object_index();
  // The agent carrying the object from above, both near the corner walls: the object 0.05 m from
  // the right wall and 0.06 m from the bottom wall, the agent 0.07 m from the right wall.
  const MovingShape carry = MovingShape::carrying(0.2, obj, Vec2(0.0, -0.35));
  const Vec2 point(1.68, -1.39);
  const Vec2 offset(0.0, -0.35);
  ClearanceModel::Gradient g;
  const double slack = clearance.evaluate(carry, point, offset, -1, &g);
  // True minimum distance: object bottom face -1.74 - 0.15 = -1.89 -> 0.06 from -1.95; object
  // right face 1.68 + 0.15 = 1.83 -> 0.12 from 1.95; agent right 1.88 -> 0.07.
  CHECK(slack <= 0.06 - params.collision_margin + 1e-9);
  CHECK(slack >= 0.06 - params.collision_margin - std::log(3.0) / params.softmin_sharpness);
  // Box2D's float geometry is exact to ~1e-7 m: a 1 mm step keeps the rounding out of the
  // quotient, and the soft-min's curvature (~beta) keeps the truncation error ~1e-4.
  const double h = 1e-3;
  for (int c = 0; c < 2; ++c) {
    const Vec2 e = c == 0 ? Vec2::UnitX() : Vec2::UnitY();
    const double dp = (clearance.evaluate(carry, point + h * e, offset, -1, nullptr) -
                       clearance.evaluate(carry, point - h * e, offset, -1, nullptr)) / (2 * h);
    const double doff = (clearance.evaluate(carry, point, offset + h * e, -1, nullptr) -
                         clearance.evaluate(carry, point, offset - h * e, -1, nullptr)) / (2 * h);
    CHECK(g.point[c] == Approx(dp).margin(1e-3));
    CHECK(g.offset[c] == Approx(doff).margin(1e-3));
  }
}

TEST_CASE("the relieved body only needs a zero distance", "[optimization][komo]") {
  const Scene scene = test::corner();
  const World world(scene);
  KomoParameters params;
  ClearanceModel clearance(world, params);
  const int obj = scene.goal_object_index();
  // Agent touching the object's left face: distance 0.
  const Vec2 touching(1.25, -1.6);
  CHECK(clearance.evaluate(MovingShape::agent(0.2), touching, Vec2::Zero(), obj, nullptr) ==
        Approx(0.0).margin(1e-6));
  CHECK(clearance.evaluate(MovingShape::agent(0.2), touching, Vec2::Zero(), -1, nullptr) ==
        Approx(-params.collision_margin).margin(1e-6));
}

TEST_CASE("dense check finds the first penetrating sample of each edge", "[optimization][komo]") {
  const World world(test::corner());
  const MovingShape agent = MovingShape::agent(0.2);
  // Edge 0 is free; edge 1 runs into the right wall (agent touches x = 1.95 at x = 1.75).
  const std::vector<Vec2> path = {Vec2(0.0, 0.0), Vec2(1.0, 0.0), Vec2(2.0, 0.0)};
  const std::vector<PenetrationSite> sites =
      find_penetrations(world, agent, path, 0, 2, 0.01, 1e-3);
  REQUIRE(sites.size() == 1u);
  CHECK(sites[0].edge == 1);
  // First sample beyond 1.751: samples are 1 cm apart from x = 1.0.
  CHECK(sites[0].s == Approx(0.76).margin(1e-9));
}

TEST_CASE("polyline resampling is even by arc length", "[optimization][komo]") {
  // An L of length 1 + 0.5: 3 segments of 0.5.
  const std::vector<Vec2> l = {Vec2(0, 0), Vec2(1, 0), Vec2(1, 0.5)};
  const std::vector<Vec2> points = resample_polyline(l, 3);
  REQUIRE(points.size() == 4u);
  CHECK((points[1] - Vec2(0.5, 0.0)).norm() < 1e-12);
  CHECK((points[2] - Vec2(1.0, 0.0)).norm() < 1e-12);
  CHECK(points[3] == Vec2(1.0, 0.5));
  CHECK(path_length(l) == Approx(1.5));
  const std::vector<Vec2> still = resample_polyline({Vec2(2, 3)}, 2);
  CHECK(still == std::vector<Vec2>(3, Vec2(2, 3)));
}

TEST_CASE("the SLSQP evaluation budget shrinks with the program's length",
          "[optimization][k_order]") {
  const KomoParameters params;
  // Up to 2 x 20 steps: the full budget; beyond, 40 x 40 / steps, never below 15.
  CHECK(params.evaluation_budget(20) == 40);
  CHECK(params.evaluation_budget(40) == 40);
  CHECK(params.evaluation_budget(60) == 26);
  CHECK(params.evaluation_budget(100) == 16);
  CHECK(params.evaluation_budget(200) == 15);
}
