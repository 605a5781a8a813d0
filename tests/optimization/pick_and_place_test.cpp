// The pick-and-place problem on Corner: a feasible transfer that validates, soft placement
// toward a subgoal inside a wall, a hard one that fails cleanly, a carry around a wall, and
// determinism.
#include "manipulation_plan/clearance.hpp"
#include "optimization/clearance.hpp"
#include "optimization/pick_and_place.hpp"
#include "scene/input_error.hpp"
#include "optimization_scenes.hpp"
#include "world/world.hpp"

#include <catch2/catch.hpp>

#include <cmath>

using namespace segman;

namespace {

/// Carry Corner's goal object from where it is to `subgoal`, the agent starting at `agent`.
PickAndPlaceProblem goal_object_problem(const Scene& scene, const Vec2& agent,
                                        const Vec2& subgoal) {
  PickAndPlaceProblem problem;
  problem.agent_start = agent;
  problem.body = scene.goal_object_index();
  problem.subgoal = subgoal;
  return problem;
}

/// Densely checked on its own (independently of the solver's verdict): the reach penetrates
/// nothing, the grasp touches, the carry penetrates nothing, at 1 mm spacing.
void require_dense_feasibility(const World& world, const PickAndPlaceResult& result) {
  const double radius = world.scene().agent.radius;
  const int S = result.grasp_step;
  const std::vector<Vec2>& x = result.trajectory;
  CHECK(std::abs(world.disc_body_distance(x[S], radius, result.body).distance) <= 1e-3);
  CHECK(find_penetrations(world, MovingShape::agent(radius), x, 0, S, 1e-3, 1e-3).empty());
  CHECK(find_penetrations(world, MovingShape::carrying(radius, result.body, result.offset), x, S,
                          2 * S, 1e-3, 1e-3)
            .empty());
}

/// require_dense_feasibility, then the validator's verdict on the result's two segments.
ValidationResult check_dense_and_validated(const Scene& scene, const World& world,
                                           const PickAndPlaceProblem& problem,
                                           const PickAndPlaceResult& result) {
  require_dense_feasibility(world, result);
  const ValidationResult validation = test::validate_segments(
      scene, problem.agent_start, problem.subgoal, to_plan_segments(result, scene));
  INFO(validation.summary);
  CHECK(validation.valid);
  return validation;
}

}  // namespace

TEST_CASE("pick-and-place moves the Corner object 0.5 m to a free subgoal and validates",
          "[optimization][pick_and_place]") {
  const KomoParameters params = test::with_solver(SEGMAN_EACH_SOLVER);
  const Scene scene = test::corner();
  const World world(scene);
  // The subgoal is 0.5 m left of (1.6, -1.6), along the bottom wall.
  const PickAndPlaceProblem problem =
      goal_object_problem(scene, scene.agent.position, Vec2(1.1, -1.6));

  const PickAndPlaceResult result = solve_pick_and_place(world, problem, params);
  INFO(result.reason);
  REQUIRE(result.feasible);
  REQUIRE(result.trajectory.size() == 41u);
  CHECK(result.grasp_step == 20);
  CHECK(result.trajectory.front() == scene.agent.position);
  CHECK((result.object_final - problem.subgoal).norm() <= 1e-3);
  CHECK((result.object_final - Vec2(1.6, -1.6)).norm() >= 0.3);
  // The grasp touches the left face (|offset| = 0.15 + 0.2), the top face, or the rounded corner
  // between them (|offset| = 0.13 sqrt(2) + 0.02 + 0.2 = 0.404 at its middle).
  CHECK(result.offset.x() >= 0.0);
  CHECK(result.offset.y() <= 0.0);
  CHECK(result.offset.norm() >= 0.35 - 1e-3);
  CHECK(result.offset.norm() <= 0.13 * std::sqrt(2.0) + 0.22 + 1e-3);
  require_dense_feasibility(world, result);

  const std::vector<Segment> segments = to_plan_segments(result, scene);
  REQUIRE(segments.size() == 2u);
  CHECK(segments[0].kind == Segment::Kind::Transit);
  CHECK(segments[1].kind == Segment::Kind::Transfer);
  CHECK(segments[1].object == "obj");
  CHECK(segments[0].agent_path.back() == segments[1].agent_path.front());
  const ValidationResult validation =
      test::validate_segments(scene, problem.agent_start, problem.subgoal, segments);
  INFO(validation.summary);
  CHECK(validation.valid);
  CHECK(validation.pnp_count == 1);
}

TEST_CASE("pick-and-place from a held grasp moves diagonally and validates",
          "[optimization][pick_and_place]") {
  const KomoParameters params = test::with_solver(SEGMAN_EACH_SOLVER);
  const Scene scene = test::corner();
  const World world(scene);
  // The agent starts touching the object's left face.
  PickAndPlaceProblem problem = goal_object_problem(scene, Vec2(1.25, -1.6), Vec2(1.2, -1.2));
  problem.slices = 30;

  const PickAndPlaceResult result = solve_pick_and_place(world, problem, params);
  INFO(result.reason);
  REQUIRE(result.feasible);
  CHECK(result.trajectory.size() == 61u);
  // The agent already touches the object where it is: the nearest grasp is kept.
  CHECK((result.trajectory[30] - problem.agent_start).norm() < 1e-2);
  check_dense_and_validated(scene, world, problem, result);
}

TEST_CASE("a held object may be touched all along the reach that regrasps it",
          "[optimization][pick_and_place]") {
  const KomoParameters params = test::with_solver(SEGMAN_EACH_SOLVER);
  const Scene scene = test::corner();
  const World world(scene);
  // bench_pick_and_place's holding problem: the agent touches the left face at (1.25, -1.6) and
  // the object goes 0.35 m up and left. That grasp would pull, so the attempt starts from the
  // push grasp at the face's lower end (1.25, -1.73), and the reach slides there and back.
  const PickAndPlaceProblem problem =
      goal_object_problem(scene, Vec2(1.25, -1.6), Vec2(1.25, -1.25));

  const PickAndPlaceResult result = solve_pick_and_place(world, problem, params);
  INFO(result.reason);
  REQUIRE(result.feasible);
  // The reach stays on the face: kept collision_margin (2 mm) off the object it starts
  // touching, every reach step of the initial guess would be violated, and the augmented
  // Lagrangian spent 22 evaluations moving them off and back, against 10 now.
  const double radius = scene.agent.radius;
  for (int t = 0; t <= result.grasp_step; ++t) {
    INFO("step " << t);
    CHECK(std::abs(world.disc_body_distance(result.trajectory[t], radius, problem.body).distance) <=
          1e-3);
    CHECK(result.trajectory[t].x() == Approx(1.25).margin(1e-3));
  }
  if (params.solver == KomoParameters::Solver::AugmentedLagrangian) CHECK(result.evaluations <= 12);
  CHECK(result.placement_error <= 1e-3);
  CHECK(check_dense_and_validated(scene, world, problem, result).pnp_count == 1);
}

TEST_CASE("a held grasp that cannot make the carry slides along the face",
          "[optimization][pick_and_place]") {
  KomoParameters params = test::with_solver(SEGMAN_EACH_SOLVER);
  params.pick_and_place_retries = 0;  // only the held grasp: no other side to fall back on
  Scene scene = test::corner();
  scene.bodies[scene.goal_object_index()].position = Vec2(0.5, 0.0);
  // A ledge under the carry, its top at y = -0.30 from x = 0.45 on: the agent held at the lower
  // end of the left face (y = -0.13, its bottom at -0.33) cannot follow the object to (1.2, 0);
  // at the middle of the face (its bottom at -0.2) it can.
  scene.walls.push_back(NamedBox{"ledge", RoundedBox{Vec2(1.25, -0.4), Vec2(1.6, 0.2), 0.0}});
  const World world(scene);
  const PickAndPlaceProblem problem =
      goal_object_problem(scene, Vec2(0.15, -0.13), Vec2(1.2, 0.0));

  const PickAndPlaceResult result = solve_pick_and_place(world, problem, params);
  INFO(result.reason);
  REQUIRE(result.feasible);
  CHECK(result.attempts == 1);
  const Vec2 grasp = result.trajectory[result.grasp_step];
  CHECK(grasp.y() >= -0.30 + 0.2 - 1e-3);  // the agent's bottom above the ledge
  CHECK(result.offset.x() == Approx(0.35).margin(1e-3));
  check_dense_and_validated(scene, world, problem, result);
}

TEST_CASE("soft placement toward a subgoal inside a wall stops next to the wall",
          "[optimization][pick_and_place]") {
  const KomoParameters params = test::with_solver(SEGMAN_EACH_SOLVER);
  const Scene scene = test::corner();
  const World world(scene);
  // The subgoal puts the object's centre on the bottom wall's axis.
  PickAndPlaceProblem problem =
      goal_object_problem(scene, scene.agent.position, Vec2(1.0, -2.0));
  problem.placement = Placement::Soft;

  const PickAndPlaceResult result = solve_pick_and_place(world, problem, params);
  INFO(result.reason);
  REQUIRE(result.feasible);
  // Nearest feasible position: the object's bottom face on the wall's inner face y = -1.95 (plus
  // the 2 mm collision margin), i.e. its centre at (1.0, -1.8): 0.2 m from the subgoal.
  CHECK(result.object_final.x() == Approx(1.0).margin(5e-3));
  CHECK(result.object_final.y() == Approx(-1.8).margin(5e-3));
  CHECK(result.object_final.y() >= -1.8);
  CHECK(result.placement_error == Approx(0.2).margin(5e-3));
  require_dense_feasibility(world, result);
  // With the object against the bottom wall the agent cannot be beside it: it holds it from
  // above (offset y <= -0.15 - 0.2 + the rounded corner's share).
  CHECK(result.offset.y() < -0.25);
}

TEST_CASE("hard placement inside a wall is infeasible with a reason",
          "[optimization][pick_and_place]") {
  const KomoParameters params = test::with_solver(SEGMAN_EACH_SOLVER);
  const Scene scene = test::corner();
  const World world(scene);
  const PickAndPlaceProblem problem =
      goal_object_problem(scene, scene.agent.position, Vec2(1.0, -2.0));
  std::mt19937_64 rng(7);
  const PickAndPlaceResult result = solve_pick_and_place(world, problem, rng, params);
  CHECK_FALSE(result.feasible);
  // The object's centre at y = -2.0 is inside the bottom wall: no touch point keeps the carried
  // compound free at the end, so no solver attempt is spent.
  CHECK(result.reason == "no grasp leaves the agent free at both ends of the carry");
  CHECK(result.attempts == 0);
  CHECK_THROWS_AS(to_plan_segments(result, scene), std::invalid_argument);
}

TEST_CASE("pick-and-place carries the object around a wall along an object path guess",
          "[optimization][pick_and_place]") {
  const KomoParameters params = test::with_solver(SEGMAN_EACH_SOLVER);
  const Scene scene = test::corner_with_divider();
  const World world(scene);
  PickAndPlaceProblem problem = goal_object_problem(scene, Vec2(1.25, -1.6), Vec2(-0.3, -0.2));
  // Object-as-agent waypoints over the top end (y = 0.45) of the divider at x = 0.3.
  problem.object_path_guess = {Vec2(1.6, -1.6), Vec2(0.8, -0.2), Vec2(0.55, 0.75),
                               Vec2(0.05, 0.75), Vec2(-0.3, -0.2)};
  problem.slices = 30;
  std::mt19937_64 rng(1);
  const PickAndPlaceResult result = solve_pick_and_place(world, problem, rng, params);
  INFO(result.reason);
  REQUIRE(result.feasible);
  CHECK(result.placement_error <= 1e-3);
  check_dense_and_validated(scene, world, problem, result);
  // The reach and the carry keep the wall clearance along their whole motion: the exact plan
  // clearance (manipulation_plan/clearance.hpp), independent of the optimizer's own check. With
  // KomoParameters::wall_clearance = 0 the augmented Lagrangian's carry came within 0.17 mm of
  // the divider here.
  Scene at_start = scene;
  at_start.agent.position = problem.agent_start;
  Plan plan;
  plan.task = scene.task;
  for (Segment& segment : to_plan_segments(result, scene)) plan.append(std::move(segment));
  const PlanClearance clearance = plan_clearance(at_start, plan);
  INFO(clearance.walls_pair << " in segment " << clearance.walls_segment);
  CHECK(clearance.walls_m >= params.wall_clearance - 1e-9);
}

TEST_CASE("a carry whose initial guess runs through a wall is not started",
          "[optimization][pick_and_place]") {
  const KomoParameters params = test::with_solver(SEGMAN_EACH_SOLVER);
  const Scene scene = test::corner_with_divider();
  const World world(scene);
  // No object path guess: the initial carry is the straight line from (1.6, -1.6) to
  // (-0.3, -0.2), which crosses the 0.1 m divider at y = -0.64, 1.1 m below its top end. Midway
  // the carried object (0.3 m wide) and the agent disc lie across the divider, deeper in it than
  // KomoParameters::max_initial_penetration (0.2 m): no solver run is started.
  const PickAndPlaceProblem problem =
      goal_object_problem(scene, Vec2(1.25, -1.6), Vec2(-0.3, -0.2));
  std::mt19937_64 rng(1);
  const PickAndPlaceResult result = solve_pick_and_place(world, problem, rng, params);
  CHECK_FALSE(result.feasible);
  INFO(result.reason);
  CHECK(result.reason.rfind("the initial carry penetrates by ", 0) == 0);
  CHECK(result.evaluations == 0);
  // Each attempt is skipped the same way: the first grasp side and one retry from the next
  // (KomoParameters::pick_and_place_retries = 1); a random restart only when asked for and
  // given a generator.
  CHECK(result.attempts == 2);
  KomoParameters with_restart = params;
  with_restart.random_restart = true;
  std::mt19937_64 rng_r(1);
  CHECK(solve_pick_and_place(world, problem, rng_r, with_restart).attempts == 3);
  CHECK(solve_pick_and_place(world, problem, with_restart).attempts == 2);
  // With the limit raised the same problem is optimized (and still fails: a rigid straight-ish
  // carry cannot get 1.1 m round the divider's end).
  KomoParameters patient = params;
  patient.max_initial_penetration = 10.0;
  std::mt19937_64 rng_b(1);
  const PickAndPlaceResult optimized = solve_pick_and_place(world, problem, rng_b, patient);
  CHECK(optimized.evaluations > 0);
  CHECK_FALSE(optimized.feasible);
}

TEST_CASE("pick-and-place is deterministic", "[optimization][pick_and_place]") {
  const KomoParameters params = test::with_solver(SEGMAN_EACH_SOLVER);
  const Scene scene = test::corner();
  const World world(scene);
  const PickAndPlaceProblem problem =
      goal_object_problem(scene, scene.agent.position, Vec2(1.0, -1.0));
  std::mt19937_64 rng_a(42);
  std::mt19937_64 rng_b(42);
  const PickAndPlaceResult a = solve_pick_and_place(world, problem, rng_a, params);
  const PickAndPlaceResult b = solve_pick_and_place(world, problem, rng_b, params);
  CHECK(a.feasible == b.feasible);
  CHECK(a.trajectory == b.trajectory);
  CHECK(a.offset == b.offset);
  CHECK(a.evaluations == b.evaluations);
}

TEST_CASE("pick-and-place rejects malformed problems", "[optimization][pick_and_place]") {
  const Scene scene = test::corner();
  const World world(scene);
  PickAndPlaceProblem problem;
  problem.body = 5;
  CHECK_THROWS_AS(solve_pick_and_place(world, problem, KomoParameters{}), InputError);
  problem.body = 0;
  problem.slices = 0;
  CHECK_THROWS_AS(solve_pick_and_place(world, problem, KomoParameters{}), InputError);
  problem.slices = 20;
  problem.subgoal = Vec2(std::nan(""), 0.0);
  CHECK_THROWS_AS(solve_pick_and_place(world, problem, KomoParameters{}), InputError);
}
