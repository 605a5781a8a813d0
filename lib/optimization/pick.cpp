#include "optimization/pick.hpp"

#include "optimization/clearance.hpp"
#include "optimization/grasp.hpp"
#include "optimization/k_order_program.hpp"
#include "optimization/profiled_optimize.hpp"
#include "scene/input_error.hpp"

#include <cmath>
#include <sstream>

namespace segman {

namespace {

void check_body(const World& world, int body) {
  if (body < 0 || body >= world.body_count()) {
    throw InputError("pick problem", "body", "no body with index " + std::to_string(body));
  }
}

}  // namespace

PickResult solve_pick(const World& world, int body, const Vec2& initial_guess,
                      const KomoParameters& params) {
  check_body(world, body);
  const double radius = world.scene().agent.radius;
  // One step x_1 from the fixed "previous state" x_0 = initial_guess: the control cost keeps the
  // grasp near the guess. The body itself is excluded from the collision constraint (touch
  // covers it); the verdict below checks the agent against it too.
  KOrderProgram program(world, params, 1);
  program.add_touch(1, body, radius);
  const int shape = program.add_shape(MovingShape::agent(radius, body_bit(body)));
  program.add_checkpoint(0, 1.0, shape);
  std::vector<Vec2> trajectory = {initial_guess,
                                  project_to_touch(world, body, radius, initial_guess)};
  profiled_optimize(program, trajectory, params);

  PickResult result;
  result.body = body;
  result.tries = 1;
  // The solver stops where the touch and the collision terms balance, which beside a wall can
  // be a hair inside its clearance: slid off it where the face leaves room.
  result.grasp = slid_off_walls_or_kept(world, body, radius, trajectory[1], params.wall_clearance,
                                        params.penetration_tolerance);
  result.offset = world.body_position(body) - result.grasp;
  result.touch_distance = world.disc_body_distance(result.grasp, radius, body).distance;
  if (std::abs(result.touch_distance) > params.touch_tolerance) {
    std::ostringstream reason;
    reason << "no touch: agent-object distance " << result.touch_distance << " m";
    result.reason = reason.str();
  } else if (!is_free(world, MovingShape::agent(radius), result.grasp,
                      params.penetration_tolerance)) {
    result.reason = "the grasp penetrates a wall or a body";
  } else if (!keeps_wall_clearance(world, MovingShape::agent(radius), result.grasp,
                                   params.wall_clearance)) {
    result.reason = "the grasp comes closer to a wall than the wall clearance";
  } else {
    result.feasible = true;
  }
  return result;
}

PickResult solve_pick(const World& world, const PickProblem& problem, std::mt19937_64& rng,
                      const KomoParameters& params) {
  check_body(world, problem.body);
  const double radius = world.scene().agent.radius;
  PickResult result;
  for (int attempt = 0; attempt < std::max(1, params.pick_tries); ++attempt) {
    const Vec2 guess =
        attempt == 0 ? problem.initial_guess
                     : random_grasp(world, problem.body, radius, rng, params.penetration_tolerance,
                                    params.random_grasp_draws);
    result = solve_pick(world, problem.body, guess, params);
    result.tries = attempt + 1;
    if (result.feasible) break;
  }
  return result;
}

}  // namespace segman
