// The forward search end to end (paper IV-B): Two Blocks through the SeGMan planner (Phase I
// blocked by type 1, Phase II relocates a bar, Phase I finishes), its determinism, the search
// record and its JSON dump; Phase II alone on Four Blocks' type-0 blockage.
#include "manipulation_plan/plan_json.hpp"
#include "manipulation_plan/validator.hpp"
#include "planner/phase1/pick_plan.hpp"
#include "planner/phase2/obstacle_removal.hpp"
#include "planner/segman_planner.hpp"
#include "planner_test_support.hpp"
#include "scene/scene_json.hpp"

#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <string>

using namespace segman;
using segman::test::obstacle_transfers;
using segman::test::task;

namespace {

constexpr std::uint64_t kSeed = 7;
constexpr double kGenerousTimeout = 120.0;  // a safety net only: the runs take about a second

/// The structural invariants of a round's forest.
void check_forest(const SearchRoundRecord& round, const Phase2Parameters& params) {
  REQUIRE_FALSE(round.nodes.empty());
  for (std::size_t i = 0; i < round.nodes.size(); ++i) {
    const NodeRecord& n = round.nodes[i];
    CHECK(n.id == static_cast<int>(i));
    CHECK(n.tree >= 0);
    CHECK(n.tree < static_cast<int>(round.trees.size()));
    CHECK(n.subset == round.trees[n.tree].subset);
    CHECK(n.logs.size() == n.subset.size());  // one scoring LOG per object of o_set
    if (n.parent < 0) {
      CHECK(n.depth == 0);
      CHECK(n.moved_object.empty());
      continue;
    }
    const NodeRecord& parent = round.nodes[n.parent];
    CHECK(n.parent < n.id);
    CHECK(n.tree == parent.tree);
    CHECK(n.depth == parent.depth + 1);
    CHECK(n.pnp_count == parent.pnp_count + 1);  // one relocation per generation
    CHECK(parent.status != "open");              // only expanded nodes have children
  }
  // Per expanded object: at most children_kept children, each a feasible candidate.
  for (const NodeRecord& n : round.nodes)
    for (const RelocationRecord& r : n.relocations) {
      int kept = 0;
      for (const CandidateRecord& c : r.candidates) {
        if (c.child < 0) continue;
        ++kept;
        CHECK(c.feasible);
        CHECK(round.nodes[c.child].parent == n.id);
        CHECK(round.nodes[c.child].moved_object == r.object);
      }
      CHECK(kept <= params.children_kept);
      CHECK(static_cast<int>(r.candidates.size()) <= params.relocation_candidates);
      if (!r.reachable) CHECK(r.candidates.empty());
    }
  for (int id : round.selections) CHECK(round.nodes[id].status != "open");
}

}  // namespace

TEST_CASE("SeGMan solves Two Blocks by relocating an obstacle, with a validated plan",
          "[phase2][search][planner]") {
  const Scene scene = task("two-blocks");
  SegmanPlanner planner;
  const PlanningOutcome outcome = planner.solve(scene, kSeed, Deadline(kGenerousTimeout));
  INFO(outcome.reason);
  REQUIRE(outcome.status == PlanningOutcome::Status::Solved);
  const ValidationResult check = validate_plan(scene, outcome.plan);
  INFO(check.summary);
  REQUIRE(check.valid);
  CHECK(obstacle_transfers(outcome.plan, scene) >= 1);

  // Phase I is blocked by type 1 (the goal pocket is closed); one round clears it.
  const SearchTrace& trace = planner.search_trace();
  REQUIRE(trace.rounds.size() == 1);
  const SearchRoundRecord& round = trace.rounds[0];
  CHECK(round.blockage_type == 1);
  CHECK(round.outcome == "cleared");
  REQUIRE(round.solution_node >= 0);
  const NodeRecord& solution = round.nodes[round.solution_node];
  CHECK(solution.status == "solution");
  CHECK(solution.depth >= 1);
  CHECK((solution.moved_object == "obj1" || solution.moved_object == "obj2"));
  // The relocations in the plan are the solution node's: its depth in obstacle transfers.
  CHECK(obstacle_transfers(outcome.plan, scene) == solution.depth);
  check_forest(round, planner.parameters().phase2);
  // Preliminary elimination started with the singletons, both of which open the pocket.
  REQUIRE(round.eliminations.size() >= 2);
  CHECK(round.eliminations[0].survived);
  CHECK(round.eliminations[1].survived);
}

TEST_CASE("the same seed gives the same Two Blocks plan", "[phase2][search][planner]") {
  const Scene scene = task("two-blocks");
  SegmanPlanner first, second;
  const PlanningOutcome a = first.solve(scene, kSeed, Deadline(kGenerousTimeout));
  const PlanningOutcome b = second.solve(scene, kSeed, Deadline(kGenerousTimeout));
  REQUIRE(a.status == PlanningOutcome::Status::Solved);
  REQUIRE(b.status == PlanningOutcome::Status::Solved);
  CHECK(plan_to_json(a.plan).dump() == plan_to_json(b.plan).dump());
  CHECK(first.search_trace().rounds[0].selections == second.search_trace().rounds[0].selections);
}

TEST_CASE("The search dump (--dump-search) writes the forest with the LOG polygons of the expanded nodes",
          "[phase2][search][planner]") {
  const Scene scene = task("two-blocks");
  const std::filesystem::path file =
      std::filesystem::temp_directory_path() / "segman_phase2_search_dump_test.json";
  std::filesystem::remove(file);
  SegmanPlanner planner;
  planner.set_search_dump(file);
  REQUIRE(planner.solve(scene, kSeed, Deadline(kGenerousTimeout)).status ==
          PlanningOutcome::Status::Solved);
  std::ifstream in(file);
  REQUIRE(in);
  const nlohmann::json dump = nlohmann::json::parse(in);
  std::filesystem::remove(file);
  CHECK(dump["format"] == "segman-search-trace");
  CHECK(dump["task"] == "two-blocks");
  CHECK(dump["seed"] == kSeed);
  REQUIRE(dump["rounds"].size() == 1);
  const nlohmann::json& round = dump["rounds"][0];
  CHECK(round["outcome"] == "cleared");
  CHECK(round["trees"].size() >= 2);
  CHECK(round["clusterings"].size() >= 1);
  bool pictured = false;
  for (const auto& node : round["nodes"]) {
    CHECK(node["logs"].size() == node["subset"].size());
    for (const auto& relocation : node["relocations"]) {
      if (!relocation["reachable"]) continue;
      REQUIRE(relocation.contains("polygons"));
      CHECK_FALSE(relocation["polygons"]["red"].empty());  // the object itself is red
      CHECK_FALSE(relocation["polygons"]["green"].empty());
      // The window's areas add up: red + green + blue = window area.
      const auto& w = relocation["window"];
      const double window_area = (w["max"][0].get<double>() - w["min"][0].get<double>()) *
                                 (w["max"][1].get<double>() - w["min"][1].get<double>());
      CHECK(relocation["red"].get<double>() + relocation["green"].get<double>() +
                relocation["blue"].get<double>() ==
            Approx(window_area).epsilon(1e-9));
      pictured = true;
    }
  }
  CHECK(pictured);
}

TEST_CASE("Phase II clears Four Blocks' type-0 blockage with validated relocations",
          "[phase2][search]") {
  const Scene scene = task("four-blocks");
  World world(scene);
  const SegmanParameters params;
  std::mt19937_64 rng(kSeed);
  const Deadline deadline(kGenerousTimeout);
  const ManipulationState start = ManipulationState::initial(scene);
  ObstacleRemoval removal(scene, world, params, rng, deadline);
  const ObstacleRemovalOutcome outcome = removal.run(start, BlockedPath::AgentToGoalObject);
  INFO(outcome.reason);
  REQUIRE(outcome.status == ObstacleRemovalOutcome::Status::Cleared);
  CHECK(outcome.relocations >= 1);
  CHECK(outcome.state.plan.pnp_count() == outcome.relocations);
  // The plan replays from the scene's start to the returned configuration, moving obstacles only.
  const ValidationResult replay =
      validate_continuation(scene, scene.initial_configuration(), outcome.state.plan.segments);
  INFO(replay.summary);
  CHECK(replay.valid);
  CHECK(obstacle_transfers(outcome.state.plan, scene) == outcome.relocations);
  // The World is left in the returned configuration, where the goal object has a pick plan.
  for (int b = 0; b < world.body_count(); ++b)
    CHECK(world.body_position(b) == outcome.state.configuration.bodies[b]);
  const PickPlan pick = find_pick_plan(world, outcome.state.configuration.agent,
                                       scene.goal_object_index(), 0, params, rng, deadline);
  CHECK(pick.found);
  check_forest(removal.record(), params.phase2);
}

TEST_CASE("the paper's eq. 2 node score also solves Two Blocks", "[phase2][search][planner]") {
  const Scene scene = task("two-blocks");
  SegmanParameters params;
  params.phase2.node_score_variant = NodeScoreVariant::Paper;
  SegmanPlanner planner(params);
  const PlanningOutcome outcome = planner.solve(scene, kSeed, Deadline(kGenerousTimeout));
  INFO(outcome.reason);
  REQUIRE(outcome.status == PlanningOutcome::Status::Solved);
  CHECK(validate_plan(scene, outcome.plan).valid);
  CHECK(obstacle_transfers(outcome.plan, scene) >= 1);
  // Eq. 2 needs S_r of the roots too: their reachability is known from the start.
  for (const NodeRecord& n : planner.search_trace().rounds[0].nodes)
    CHECK(n.reachable_objects >= 0);
}

TEST_CASE("an expired deadline stops Phase II and leaves the World as it found it",
          "[phase2][search]") {
  const Scene scene = task("four-blocks");
  World world(scene);
  const SegmanParameters params;
  std::mt19937_64 rng(kSeed);
  const Deadline expired(1e-9);
  while (!expired.expired()) {
  }
  ObstacleRemoval removal(scene, world, params, rng, expired);
  const ManipulationState start = ManipulationState::initial(scene);
  const ObstacleRemovalOutcome outcome = removal.run(start, BlockedPath::AgentToGoalObject);
  CHECK(outcome.status == ObstacleRemovalOutcome::Status::Timeout);
  CHECK(outcome.state.plan.segments.empty());
  CHECK(removal.record().outcome == "timeout");
  for (int b = 0; b < world.body_count(); ++b)
    CHECK(world.body_position(b) == scene.initial_configuration().bodies[b]);
}

TEST_CASE("a stuck carry Phase I could go on without gets the smaller expansion budget",
          "[phase2][search]") {
  // Four Blocks' type-0 blockage, which the search clears with the full budget: handed over as
  // a stuck carry (phase_one_could_go_on) with stuck_carry_expansions = 0, the search expands
  // nothing and gives the carry back to Phase I.
  const Scene scene = task("four-blocks");
  SegmanParameters params;
  params.phase2.stuck_carry_expansions = 0;
  const ManipulationState start = ManipulationState::initial(scene);
  const auto run = [&](bool could_go_on) {
    World world(scene);
    std::mt19937_64 rng(kSeed);
    const Deadline deadline(kGenerousTimeout);
    ObstacleRemoval removal(scene, world, params, rng, deadline);
    Blockage blocked(BlockedPath::AgentToGoalObject);
    blocked.phase_one_could_go_on = could_go_on;
    return removal.run(start, blocked);
  };
  const ObstacleRemovalOutcome stuck = run(true);
  CHECK(stuck.status == ObstacleRemovalOutcome::Status::Failed);
  CHECK(stuck.expansions == 0);
  CHECK(stuck.reason == "expansion limit (0) reached");
  CHECK(run(false).status == ObstacleRemovalOutcome::Status::Cleared);
}
