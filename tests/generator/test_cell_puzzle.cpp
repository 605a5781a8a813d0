// The cell puzzle that certifies generated scenes, on lattices small enough to solve by hand.
#include "generator/cell_puzzle.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <deque>
#include <map>
#include <random>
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
  // The same fewest moves; the whole puzzle's tighter bound (the object's fewest moves alone,
  // with the agent's side) may expand fewer states and pick another of the shortest solutions.
  const CellPuzzle p = parse({"..G",
                              ".#.",
                              "AOB"});
  for (const BoxRule rule : {BoxRule::Removed, BoxRule::AsWalls, BoxRule::Movable}) {
    const CellSolution one = solve_cell_puzzle(p, rule, 1000), whole = solve_whole_puzzle(p, rule, 1000);
    CHECK(one.status == whole.status);
    CHECK(one.manipulations == whole.manipulations);
    CHECK(whole.expanded <= one.expanded);
  }
}

TEST_CASE("the whole puzzle's bound proves a turn without a loop impossible before searching",
          "[generator][cell_puzzle]") {
  // The object alone cannot be taken round the corner (the agent cannot get past it), so its
  // fewest moves alone are infinite at the start and nothing is expanded.
  const CellPuzzle p = parse({"##G",
                              "##.",
                              "AO."});
  const CellSolution s = solve_whole_puzzle(p, BoxRule::Removed, 1000);
  CHECK(s.status == CellSolution::Status::Unsolvable);
  CHECK(s.expanded == 0);
  CHECK(solve_cell_puzzle(p, BoxRule::Removed, 1000).expanded > 0);
}

TEST_CASE("the whole puzzle takes an object round a corner by a regrasp over a ring",
          "[generator][cell_puzzle]") {
  // The object goes right into the corner cell (2,0), where nothing can push it up; the agent
  // walks round the ring to pull it up to (2,1), back round to push it up to (2,2), and round
  // again to push it right onto the goal: by hand 4 moves, its wall-only distance.
  const CellPuzzle p = parse({"...G",
                              ".#..",
                              "AO.#"});
  const CellSolution s = solve_whole_puzzle(p, BoxRule::Removed, 1000);
  REQUIRE(s.solved());
  CHECK(s.manipulations == 4);
  CHECK(s.manipulations == solve_cell_puzzle(p, BoxRule::Removed, 1000).manipulations);
}

namespace {

/// The fewest pushes and pulls of the whole puzzle by an exhaustive 0-1 breadth-first search over
/// (the agent's exact cell, every body's cell): a walk step costs 0, a push or pull 1. No bound,
/// no region names: the reference the A* search must match. -1 when unsolvable.
int reference_fewest_moves(const CellPuzzle& p) {
  std::vector<Cell> goals{p.goal};
  std::vector<Cell> start{p.agent, p.object};
  for (const auto& g : p.more_goals) start.push_back(g.object), goals.push_back(g.goal);
  start.insert(start.end(), p.boxes.begin(), p.boxes.end());
  std::map<std::vector<Cell>, int> best;
  std::deque<std::pair<std::vector<Cell>, int>> queue{{start, 0}};
  best[start] = 0;
  const auto body_at = [](const std::vector<Cell>& s, Cell c) {
    for (std::size_t i = 1; i < s.size(); ++i)
      if (s[i] == c) return static_cast<int>(i);
    return -1;
  };
  const auto open = [&](const std::vector<Cell>& s, Cell c) { return c != kNoCell && !p.map.is_wall(c) && body_at(s, c) < 0; };
  while (!queue.empty()) {
    auto [s, cost] = queue.front();
    queue.pop_front();
    if (best[s] < cost) continue;
    bool done = true;
    for (std::size_t i = 0; i < goals.size(); ++i) done = done && s[1 + i] == goals[i];
    if (done) return cost;
    const auto relax = [&](std::vector<Cell> next, int c) {
      const auto it = best.find(next);
      if (it != best.end() && it->second <= c) return;
      best[next] = c;
      if (c == cost) queue.emplace_front(std::move(next), c);
      else queue.emplace_back(std::move(next), c);
    };
    const Cell a = s[0];
    for (int d = 0; d < 4; ++d) {
      const Cell n = p.map.step(a, d);
      if (n == kNoCell || p.map.is_wall(n)) continue;
      if (const int b = body_at(s, n); b >= 0) {  // push
        const Cell beyond = p.map.step(n, d);
        if (!open(s, beyond)) continue;
        std::vector<Cell> next = s;
        next[static_cast<std::size_t>(b)] = beyond, next[0] = n;
        relax(std::move(next), cost + 1);
        continue;
      }
      std::vector<Cell> walk = s;
      walk[0] = n;
      relax(walk, cost);
      if (const int b = body_at(s, p.map.step(a, (d + 2) % 4)); b >= 0) {  // pull
        walk[static_cast<std::size_t>(b)] = a;
        relax(std::move(walk), cost + 1);
      }
    }
  }
  return -1;
}

}  // namespace

TEST_CASE("the whole puzzle's fewest moves match an exhaustive search on small random puzzles",
          "[generator][cell_puzzle]") {
  // 5 x 4 lattices, a quarter walls, two goal objects and zero to two boxes, drawn from a fixed
  // seed: every status and fewest count must be the exhaustive search's.
  std::mt19937 random(20261224);
  int solved = 0, unsolvable = 0;
  for (int trial = 0; trial < 300; ++trial) {
    CellMap map(5, 4);
    std::vector<Cell> free;
    for (Cell c = 0; c < map.cell_count(); ++c)
      if (random() % 4 == 0) map.set_wall(c, true);
      else free.push_back(c);
    const std::size_t boxes = trial % 3;
    if (free.size() < 6 + boxes) continue;
    std::shuffle(free.begin(), free.end(), random);
    CellPuzzle p{map, free[0], free[1], free[2], {}, {{free[3], free[4]}}};
    for (std::size_t b = 0; b < boxes; ++b) p.boxes.push_back(free[5 + b]);
    const int fewest = reference_fewest_moves(p);
    const CellSolution s = solve_whole_puzzle(p, BoxRule::Movable, 1000000);
    INFO("trial " << trial);
    if (fewest < 0) {
      CHECK(s.status == CellSolution::Status::Unsolvable);
      ++unsolvable;
    } else {
      REQUIRE(s.solved());
      CHECK(s.manipulations == fewest);
      ++solved;
    }
  }
  // Both outcomes occur, so the comparison is not vacuous.
  CHECK(solved > 30);
  CHECK(unsolvable > 30);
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

TEST_CASE("the single-object search's count is at least the fewest, its status exact",
          "[generator][cell_puzzle]") {
  // solve_cell_puzzle keeps the first way it finds to a state (the committed suites of the
  // grid, rooms and large families were certified so), which A* does not promise is the
  // cheapest; the whole puzzle's search is exact.
  std::mt19937 random(20261225);
  int checked = 0;
  for (int trial = 0; trial < 300; ++trial) {
    CellMap map(5, 4);
    std::vector<Cell> free;
    for (Cell c = 0; c < map.cell_count(); ++c)
      if (random() % 4 == 0) map.set_wall(c, true);
      else free.push_back(c);
    const std::size_t boxes = 1 + trial % 3;
    if (free.size() < 4 + boxes) continue;
    std::shuffle(free.begin(), free.end(), random);
    CellPuzzle p{map, free[0], free[1], free[2], {}, {}};
    for (std::size_t b = 0; b < boxes; ++b) p.boxes.push_back(free[3 + b]);
    const int fewest = reference_fewest_moves(p);
    const CellSolution s = solve_cell_puzzle(p, BoxRule::Movable, 1000000);
    INFO("trial " << trial);
    CHECK(s.solved() == (fewest >= 0));
    if (s.solved()) {
      CHECK(s.manipulations >= fewest);
      CHECK(solve_whole_puzzle(p, BoxRule::Movable, 1000000).manipulations == fewest);
      ++checked;
    }
  }
  CHECK(checked > 30);
}
