// Planner defects found on generated scenes, each on a small hand-drawn lattice that reproduced
// it (0.3 m cells, a 0.27 m agent: one-cell corridors leave it 1.5 cm a side). Every scene is
// certified by the cell puzzle first, so a failure here is the planner's, not the scene's.
#include "generator/cell_puzzle.hpp"
#include "planner/segman_planner.hpp"
#include "planner_test_support.hpp"

#include <catch2/catch.hpp>

using namespace segman;

namespace {

/// Requires the drawing to be solvable at cell level with its boxes movable, and, when it has
/// boxes, not with them as walls (they must be moved).
void require_certified(const std::vector<std::string>& rows) {
  const generator::CellPuzzle puzzle = generator::cell_puzzle_from_rows(rows);
  REQUIRE(generator::solve_cell_puzzle(puzzle, generator::BoxRule::Movable, 100000).solved());
  if (!puzzle.boxes.empty())
    REQUIRE(generator::solve_cell_puzzle(puzzle, generator::BoxRule::AsWalls, 100000).status ==
            generator::CellSolution::Status::Unsolvable);
}

Plan solve(const std::string& name, const std::vector<std::string>& rows, std::uint64_t seed) {
  require_certified(rows);
  SegmanPlanner planner;
  return test::solved_plan(planner, test::lattice_scene(name, rows), seed);
}

}  // namespace

TEST_CASE("a box in the only doorway: Phase I sees the doorway Phase II opened",
          "[planner][segman][lattice]") {
  // Phase I cannot reach the goal object (type 0), Phase II moves the box out of the doorway,
  // and Phase I must then plan in the configuration Phase II left: its reachability grid was
  // once cached by the goal object's position alone and still had the box in the doorway, so
  // every grasp was "not in the agent's free component" until the round limit.
  // Seeds 1, 2 and 4 failed so.
  const std::vector<std::string> rows{".....",
                                      "..A..",
                                      ".....",
                                      "##B##",
                                      ".....",
                                      ".O..G"};
  for (const std::uint64_t seed : {1, 2, 4}) {
    const Plan plan = solve("doorway-box", rows, seed);
    CHECK(test::obstacle_transfers(plan, test::lattice_scene("doorway-box", rows)) >= 1);
  }
}
