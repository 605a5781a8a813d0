// Phase I's outer iterations (HybridManipulation::run, paper IV-A) on a goal the
// object can reach but the agent cannot carry it to: how many object paths each iteration plans.
#include "planner/manipulation_state.hpp"
#include "planner/phase1/hybrid_manipulation.hpp"
#include "planner_test_support.hpp"
#include "world/world.hpp"

#include <catch2/catch.hpp>

#include <random>
#include <string>

using namespace segman;

namespace {

// The runs count iterations; the deadline only guards against a hang: the planner tests' own
// (test::kTestDeadlineS, longer in the sanitizer build, where the 20-iteration run took 142 s on
// a loaded machine and a 120 s deadline cut it short).

/// Corner with its goal at the dead end of a tube along the top wall, 0.38 m high: the object
/// (0.30 m, 0.36 m as an object-as-agent footprint) fits, the agent (0.40 m) does not, so the
/// object can be pushed in only until the agent meets the tube's mouth, 0.7 m short of the goal.
Scene tube_scene() {
  Scene scene = test::task("corner");
  const double roof = 1.95, floor = roof - 0.38, mouth = -0.6, end = -1.95;
  scene.walls.push_back(NamedBox{
      "tube_floor", RoundedBox{Vec2(0.5 * (mouth + end), floor - 0.05), Vec2(mouth - end, 0.1), 0.0}});
  scene.goal.center = Vec2(-1.6, 0.5 * (roof + floor));
  return scene;
}

/// Object paths planned by one Phase I run on the tube scene with `iterations` outer iterations
/// (and the stall rule off unless `stalled_iterations` is given).
SubgoalCounts run_stuck(bool resume_at_finest_level, int iterations, int stalled_iterations = 0,
                        std::string* reason = nullptr) {
  const Scene scene = tube_scene();
  SegmanParameters params;
  params.max_outer_iterations = iterations;
  params.resume_at_finest_level = resume_at_finest_level;
  params.max_stalled_iterations = stalled_iterations;
  World world(scene);
  std::mt19937_64 rng(1);
  const Deadline deadline(test::kTestDeadlineS);
  HybridManipulation phase1(scene, world, params, rng, deadline);
  ManipulationState state = ManipulationState::initial(scene);
  const PhaseOneOutcome outcome = phase1.run(state);
  INFO(outcome.reason);
  REQUIRE(outcome.kind == PhaseOneOutcome::Kind::Failed);  // the iteration limit, not a timeout
  if (reason) *reason = outcome.reason;
  return phase1.subgoal_counts();
}

}  // namespace

TEST_CASE("Phase I: after the first outer iteration, the next ones resume at the finest level",
          "[planner][phase1]") {
  // Iteration 1 runs levels 0, 1, 2 (stuck in the tube) and level 2 with a blocker ahead of the
  // object (no path: the blocker closes the tube): 4 object paths. Every later iteration starts
  // where the last one got stuck: level 2, then level 2 with the blocker: 2 object paths.
  CHECK(run_stuck(true, 3).object_paths == 4 + 2 + 2);
  CHECK(run_stuck(true, 1).object_paths == 4);
  // The reference's loop starts every iteration at level 0: 4 object paths each.
  CHECK(run_stuck(false, 3).object_paths == 3 * 4);
}

TEST_CASE("Phase I: outer iterations that leave the goal object where it was stop the run early",
          "[planner][phase1]") {
  // Iteration 1 carries the object into the tube (4 object paths); every later one starts from
  // the same place, gets stuck there again (2 object paths) and leaves the object where it was.
  // With SegmanParameters::max_stalled_iterations = 4 the run stops after the fourth of those:
  // 4 + 4 * 2 object paths, not the 4 + 19 * 2 of the whole iteration limit.
  std::string reason;
  CHECK(run_stuck(true, 20, 4, &reason).object_paths == 4 + 4 * 2);
  CHECK(reason.find("stalled") != std::string::npos);
  // Without the rule all 19 later iterations run, each stuck where the first one got stuck. (Before
  // the way the object came needed a whole arc of its path, an iteration that moved the object a
  // millimetre took the first 4 cm of a raw object path, pointing out of the tube, for it and made
  // room backwards: 41 object paths.)
  CHECK(run_stuck(true, 20, 0, &reason).object_paths == 4 + 19 * 2);
  CHECK(reason.find("iteration limit") != std::string::npos);
}

TEST_CASE("Phase I: a goal object that plugs the mouth of a corridor is carried on to make room",
          "[planner][phase1][lattice]") {
  // The object comes out of a one-cell corridor into a room, where the goal is one cell up. The
  // agent, behind it in the corridor, can neither push it up (a wall below) nor reach the side
  // above it to pull, since the object itself plugs the corridor's mouth: every outer iteration
  // got stuck at the same place (a generated rooms scene failed so). Carried on past the mouth
  // (HybridManipulation::make_room), the object lets the agent out into the room and round it.
  const Scene scene = test::lattice_scene("corridor-mouth", {"....#...#",
                                                             "....#...#",
                                                             "..G##...#",
                                                             ".....O.A."});
  const auto outcome = [&](double room_max_diameters, std::uint64_t seed, bool route = true) {
    SegmanParameters params;
    params.room_max_diameters = room_max_diameters;
    params.regrasp_route.enabled = route;
    World world(scene);
    std::mt19937_64 rng(seed);
    const Deadline deadline(test::kTestDeadlineS);
    HybridManipulation phase1(scene, world, params, rng, deadline);
    ManipulationState state = ManipulationState::initial(scene);
    const PhaseOneOutcome result = phase1.run(state);
    INFO(result.reason);
    if (result.kind == PhaseOneOutcome::Kind::Reached)
      CHECK(validate_plan(scene, state.plan).valid);
    return result.kind;
  };
  // Seeds 1-10 all reach the goal; without making room (and without the regrasp-aware route,
  // which turns the object there too) 6 of them fail (1, 3, 5, 7, 8 and 10), the other four by a
  // lucky object path.
  for (const std::uint64_t seed : {1, 2, 3, 4, 5})
    CHECK(outcome(SegmanParameters{}.room_max_diameters, seed) == PhaseOneOutcome::Kind::Reached);
  for (const std::uint64_t seed : {1, 3, 5})
    CHECK(outcome(0.0, seed, /*route=*/false) == PhaseOneOutcome::Kind::Failed);
  // The regrasp-aware route alone (all six of them): carried out of the mouth, regrasped from the
  // room's side.
  for (const std::uint64_t seed : {1, 3, 5})
    CHECK(outcome(0.0, seed) == PhaseOneOutcome::Kind::Reached);
}

TEST_CASE("Phase I: after an uncleared blockage, stuck carries are handed over again elsewhere",
          "[planner][phase1]") {
  // The tube scene with a movable box out of the way: stuck in the tube, Phase I hands the stuck
  // carry over (the blocker ahead of the object closes every route, and an obstacle might be
  // moved). Once the removal failed (keep_stuck_carries), a run from the same place keeps to its
  // own iterations; a run from a state whose goal object is elsewhere hands over again, unless
  // no removal round is left (for good).
  Scene scene = tube_scene();
  scene.bodies.push_back(
      Body{"box", Vec2(1.5, 1.5), {NamedBox{"box", RoundedBox{Vec2::Zero(), Vec2(0.2, 0.2), 0.02}}}});
  scene.movable_obstacles = {"box"};
  SegmanParameters params;
  params.max_outer_iterations = 1;  // a run that does not hand over fails after one iteration
  World world(scene);
  std::mt19937_64 rng(1);
  const Deadline deadline(test::kTestDeadlineS);
  HybridManipulation phase1(scene, world, params, rng, deadline);
  ManipulationState stuck = ManipulationState::initial(scene);
  const PhaseOneOutcome first = phase1.run(stuck);
  INFO(first.reason);
  REQUIRE(first.kind == PhaseOneOutcome::Kind::NoObjectPath);
  REQUIRE(first.phase_one_could_go_on);
  const Vec2 in_tube = world.body_position(scene.goal_object_index());
  REQUIRE(in_tube.x() < -0.5);  // pushed into the tube, far from its start (1.6, -1.6)

  phase1.keep_stuck_carries();
  ManipulationState again = stuck;
  CHECK(phase1.run(again).kind == PhaseOneOutcome::Kind::Failed);  // the iteration limit

  ManipulationState elsewhere = ManipulationState::initial(scene);
  world.set_configuration(elsewhere.configuration);
  const PhaseOneOutcome handed = phase1.run(elsewhere);
  CHECK(handed.kind == PhaseOneOutcome::Kind::NoObjectPath);
  CHECK(handed.phase_one_could_go_on);

  phase1.keep_stuck_carries(/*for_good=*/true);
  ManipulationState for_good = ManipulationState::initial(scene);
  world.set_configuration(for_good.configuration);
  const PhaseOneOutcome kept = phase1.run(for_good);
  INFO(kept.reason);
  CHECK(kept.kind == PhaseOneOutcome::Kind::Failed);
}
