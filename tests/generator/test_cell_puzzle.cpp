// The cell puzzle that certifies generated scenes, on lattices small enough to solve by hand.
#include "generator/cell_puzzle.hpp"

#include <catch2/catch.hpp>

#include <string>

using namespace segman::generator;

namespace {

CellPuzzle parse(const std::vector<std::string>& rows) { return cell_puzzle_from_rows(rows); }

}  // namespace

TEST_CASE("a straight corridor is two pushes", "[generator][cell_puzzle]") {
  const CellPuzzle p = parse({"A.O.G"});
  const CellSolution s = solve_cell_puzzle(p, BoxRule::Removed, 1000);
  REQUIRE(s.solved());
  CHECK(s.manipulations == 2);
  CHECK(s.object_moves == 2);
  CHECK(s.object_route == std::vector<Cell>{2, 3, 4});
}

TEST_CASE("a turn in a one-cell corridor without a loop cannot be made", "[generator][cell_puzzle]") {
  // The object reaches the corner, but the agent can then get neither below it (to push it up)
  // nor above it (to pull it): the object itself closes the only way.
  const CellPuzzle p = parse({"##G",
                              "##.",
                              "AO."});
  const CellSolution s = solve_cell_puzzle(p, BoxRule::Removed, 1000);
  CHECK(s.status == CellSolution::Status::Unsolvable);
}

TEST_CASE("a loop lets the agent round the object to pull it round the turn",
          "[generator][cell_puzzle]") {
  // Push right, walk round the ring, pull up, walk back round, push up: three moves of the
  // object, which is also the fewest its route of three cells allows.
  const CellPuzzle p = parse({"..G",
                              ".#.",
                              "AO."});
  const CellSolution s = solve_cell_puzzle(p, BoxRule::Removed, 1000);
  REQUIRE(s.solved());
  CHECK(s.manipulations == 3);
  CHECK(s.object_moves == 3);
  CHECK(s.object_route.size() == 4);
}

TEST_CASE("a box in the way is critical as a wall and is pulled aside when movable",
          "[generator][cell_puzzle]") {
  const CellPuzzle p = parse({"A..###",
                              "..B.OG"});
  const CellSolution relaxed = solve_cell_puzzle(p, BoxRule::Removed, 1000);
  REQUIRE(relaxed.solved());
  CHECK(relaxed.manipulations == 1);
  CHECK(solve_cell_puzzle(p, BoxRule::AsWalls, 1000).status == CellSolution::Status::Unsolvable);
  // Pull the box one cell left, walk round it over the top row, push the object.
  const CellSolution movable = solve_cell_puzzle(p, BoxRule::Movable, 1000);
  REQUIRE(movable.solved());
  CHECK(movable.manipulations == 2);
  CHECK(movable.box_moves == 1);
  CHECK(movable.object_moves == 1);
}

TEST_CASE("the search stops at its budget and says so", "[generator][cell_puzzle]") {
  const CellPuzzle p = parse({"..G",
                              ".#.",
                              "AO."});
  CHECK(solve_cell_puzzle(p, BoxRule::Removed, 1).status == CellSolution::Status::BudgetExhausted);
}

TEST_CASE("an object already at the goal needs nothing", "[generator][cell_puzzle]") {
  CellPuzzle p = parse({"A.OG"});
  p.goal = p.object;
  const CellSolution s = solve_cell_puzzle(p, BoxRule::Movable, 10);
  REQUIRE(s.solved());
  CHECK(s.manipulations == 0);
}

TEST_CASE("text rows: y grows upwards; bad drawings are refused", "[generator][cell_puzzle]") {
  const CellPuzzle p = parse({"G.#",
                              "AOB"});
  CHECK(p.map.width() == 3);
  CHECK(p.agent == p.map.cell(0, 0));
  CHECK(p.goal == p.map.cell(0, 1));
  CHECK(p.map.is_wall(p.map.cell(2, 1)));
  CHECK(p.boxes == std::vector<Cell>{p.map.cell(2, 0)});
  CHECK_THROWS_AS(parse({"AOG", ".."}), std::invalid_argument);
  CHECK_THROWS_AS(parse({"AOGx"}), std::invalid_argument);
  CHECK_THROWS_AS(parse({"AO.."}), std::invalid_argument);
  CHECK_THROWS_AS(parse({"AOGA"}), std::invalid_argument);
}

TEST_CASE("the whole puzzle with one goal object is the single-object puzzle", "[generator][cell_puzzle]") {
  const CellPuzzle p = parse({"..G",
                              ".#.",
                              "AOB"});
  for (const BoxRule rule : {BoxRule::Removed, BoxRule::AsWalls, BoxRule::Movable}) {
    const CellSolution one = solve_cell_puzzle(p, rule, 1000), whole = solve_whole_puzzle(p, rule, 1000);
    CHECK(one.status == whole.status);
    CHECK(one.manipulations == whole.manipulations);
    CHECK(one.expanded == whole.expanded);
    CHECK(one.object_route == whole.object_route);
  }
}

TEST_CASE("two goals stacked in a one-cell pocket are filled deepest first", "[generator][cell_puzzle]") {
  // The pocket is the column x = 2 above a hall two cells high; 'G' (the first object's goal) is
  // its deepest cell, goal 2 the cell below. An object goes up the pocket only pushed from below
  // (pulled in, the agent would be shut in above it), and a placed object closes the pocket, so
  // the object with the deeper goal must go first, whichever it is.
  CellPuzzle p = parse({"##G##",
                        "##.##",
                        "##.##",
                        "....O",
                        "..A.."});
  p.more_goals.push_back({p.map.cell(0, 1), p.map.cell(2, 3)});
  const CellSolution s = solve_whole_puzzle(p, BoxRule::Removed, 100000);
  REQUIRE(s.solved());
  CHECK(s.arrival_order == std::vector<int>{0, 1});
  // By hand: 'O' pulled left twice to the pocket's mouth and pushed up three times, the other
  // pulled right twice and pushed up twice: 9, the objects' Manhattan distances, so the fewest.
  CHECK(s.manipulations == 9);
  CellPuzzle swapped = p;
  std::swap(swapped.goal, swapped.more_goals[0].goal);
  const CellSolution t = solve_whole_puzzle(swapped, BoxRule::Removed, 100000);
  REQUIRE(t.solved());
  CHECK(t.arrival_order == std::vector<int>{1, 0});
}
