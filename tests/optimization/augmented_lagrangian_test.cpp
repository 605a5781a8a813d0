// The augmented-Lagrangian solver of the k-order programs on small hand-built problems whose
// answers are known: equalities met to 1e-6 m, a clearance held at a wall, an infeasible problem
// given up quickly.
#include "optimization/clearance.hpp"
#include "optimization/k_order_program.hpp"
#include "optimization_scenes.hpp"
#include "world/world.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

using namespace segman;

namespace {

KomoParameters augmented_lagrangian() {
  return test::with_solver(KomoParameters::Solver::AugmentedLagrangian);
}

/// Corner's bottom wall: both fixed ends of a 6-step agent motion 1 cm too low for the agent
/// (y = -1.76: its disc reaches -1.96, the wall's face is at -1.95), a checkpoint at every step
/// between, so the steps must rise to y >= -1.95 + 0.2 + margin; `x` is the straight guess.
struct WallProblem {
  World world{test::corner()};
  KomoParameters params = augmented_lagrangian();
  KOrderProgram program{world, params, 6};
  int agent = program.add_shape(MovingShape::agent(0.2));
  std::vector<Vec2> x;

  WallProblem() {
    program.fix_end();
    for (int t = 1; t <= 5; ++t) program.add_checkpoint(t - 1, 1.0, agent);
    for (int t = 0; t <= 6; ++t) x.emplace_back(-0.5 + t / 6.0, -1.76);
  }
};

}  // namespace

TEST_CASE("augmented Lagrangian: a straight carry meets its touch and its hard target",
          "[optimization][augmented_lagrangian]") {
  // Corner: the agent 0.3 m left of the object's left face reaches it in 4 steps (touch at
  // x_4, agent at x = 1.25) and carries it 0.4 m up in 4 more (x_8 - x_4 = (0, 0.4)).
  const Scene scene = test::corner();
  const World world(scene);
  const int obj = scene.goal_object_index();
  const KomoParameters params = augmented_lagrangian();
  KOrderProgram program(world, params, 8);
  program.add_touch(4, obj, 0.2);
  program.add_relative_target(8, 4, Vec2(0.0, 0.4), true);
  std::vector<Vec2> x(9);
  for (int t = 0; t <= 4; ++t) x[t] = Vec2(0.95 + 0.07 * t, -1.6);  // stops 2 cm short
  for (int t = 5; t <= 8; ++t) x[t] = x[4] + Vec2(0.0, 0.1 * (t - 4));
  const KOrderProgram::Outcome outcome = program.optimize(x);
  CHECK(outcome.status == SolverStatus::Converged);
  CHECK(std::abs(world.disc_body_distance(x[4], 0.2, obj).distance) <= 1e-6);
  CHECK((x[8] - x[4] - Vec2(0.0, 0.4)).norm() <= 1e-6);
  CHECK(outcome.violation <= 1e-6);
  CHECK(x[0] == Vec2(0.95, -1.6));
  CHECK(outcome.evaluations <= 15);
  CHECK(outcome.iterations >= 1);
}

TEST_CASE("augmented Lagrangian: checkpoints next to a wall keep their clearance",
          "[optimization][augmented_lagrangian]") {
  WallProblem wall;
  const World& world = wall.world;
  const KomoParameters& params = wall.params;
  std::vector<Vec2>& x = wall.x;
  const KOrderProgram::Outcome outcome = wall.program.optimize(x);
  CHECK(outcome.violation <= 1e-6);
  ClearanceModel clearance(world, params);
  double lowest = 1.0;
  for (int t = 1; t <= 5; ++t) {
    const double slack = clearance.evaluate(MovingShape::agent(0.2), x[t], Vec2::Zero(), -1,
                                            nullptr);
    CHECK(slack >= -1e-6);
    lowest = std::min(lowest, slack);
  }
  // The cost pulls the steps down toward the ends: the clearance is active at the optimum.
  CHECK(lowest <= 1e-3);
  CHECK(x[6] == Vec2(0.5, -1.76));
}

TEST_CASE("augmented Lagrangian: an infeasible problem is given up early",
          "[optimization][augmented_lagrangian]") {
  // The hard target puts the agent 0.1 m into the bottom wall, where its checkpoint forbids it.
  const World world(test::corner());
  const KomoParameters params = augmented_lagrangian();
  KOrderProgram program(world, params, 4);
  program.add_relative_target(4, 0, Vec2(0.0, -0.4), true);
  const int agent = program.add_shape(MovingShape::agent(0.2));
  for (int t = 1; t <= 4; ++t) program.add_checkpoint(t - 1, 1.0, agent);
  std::vector<Vec2> x(5);
  for (int t = 0; t <= 4; ++t) x[t] = Vec2(0.0, -1.55 - 0.1 * t);
  const KOrderProgram::Outcome outcome = program.optimize(x);
  CHECK(outcome.violation > params.abandon_violation);
  CHECK(outcome.status == SolverStatus::Stalled);
  // Well inside the budget: the early exit, not the budget, ended it.
  CHECK(outcome.evaluations < params.al_max_evaluations / 2);
}

TEST_CASE("augmented Lagrangian: a re-run from the last solution starts from its multipliers",
          "[optimization][augmented_lagrangian]") {
  // The wall problem above, solved once; then a checkpoint joins at an edge midpoint (as the
  // dense refinement adds one where a motion cut a corner) and the program is solved again from
  // its solution, once with the first run's multipliers and once with fresh ones.
  WallProblem wall;
  KOrderProgram& program = wall.program;
  std::vector<Vec2>& x = wall.x;
  KOrderProgram::Multipliers multipliers;
  const KOrderProgram::Outcome first = program.optimize(x, &multipliers);
  REQUIRE(first.violation <= 1e-6);
  // One kappa per checkpoint; the clearances are active at the optimum, so some are positive.
  REQUIRE(multipliers.checkpoint.size() == 5);
  CHECK(*std::max_element(multipliers.checkpoint.begin(), multipliers.checkpoint.end()) > 0.0);
  CHECK(multipliers.equality.empty());

  program.add_checkpoint(2, 0.5, wall.agent);
  std::vector<Vec2> warm_x = x;
  std::vector<Vec2> cold_x = x;
  KOrderProgram::Multipliers warm = multipliers;
  KOrderProgram::Multipliers cold;
  const KOrderProgram::Outcome warm_run = program.optimize(warm_x, &warm);
  const KOrderProgram::Outcome cold_run = program.optimize(cold_x, &cold);
  CHECK(warm_run.violation <= 1e-6);
  CHECK(cold_run.violation <= 1e-6);
  CHECK(warm.checkpoint.size() == 6);
  // Fresh multipliers let the first Newton steps pull the steps off the wall's clearance and
  // back; the kept ones hold them there from the start.
  CHECK(warm_run.evaluations < cold_run.evaluations);
  INFO("warm " << warm_run.evaluations << " cold " << cold_run.evaluations);
  CHECK(warm_run.evaluations <= 3);
}
