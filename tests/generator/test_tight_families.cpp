// The tight families (bays, maze, pockets): deterministic scenes whose whole puzzle is certified
// (every goal object and box in place, movable together), whose layouts are what their names say,
// and whose difficulty floor holds.
#include "generator/families.hpp"
#include "world/scene_check.hpp"
#include "scene/scene_json.hpp"

#include <catch2/catch.hpp>

using namespace segman;
using namespace segman::generator;

namespace {

GenerationParameters tight(Family family, int count, int goals_min, int goals_max) {
  GenerationParameters p = default_parameters(family);
  p.count = count;
  p.seed = 11;
  p.goals = {goals_min, goals_max};
  return p;
}

int free_neighbours(const CellMap& map, Cell c) {
  int n = 0;
  for (int d = 0; d < 4; ++d)
    if (const Cell s = map.step(c, d); s != kNoCell && !map.is_wall(s)) ++n;
  return n;
}

/// The certificate checked again from the puzzle alone.
void check_certificate(const GenerationParameters& p, int index, const GeneratedScene& made) {
  const CellPuzzle& puzzle = made.puzzle;
  const int k = movables_for(p, index);
  CHECK(static_cast<int>(puzzle.boxes.size()) == k);
  CHECK(static_cast<int>(puzzle.more_goals.size()) + 1 == goals_for(p, index));
  CHECK(made.scene.generator->certificate.at("whole_puzzle") == 1);
  const CellSolution whole = solve_whole_puzzle(puzzle, BoxRule::Movable, p.solver_budget);
  REQUIRE(whole.solved());
  CHECK(whole.manipulations == made.scene.generator->certificate.at("manipulations"));
  CHECK(whole.manipulations >= p.min_manipulations);
  if (k > 0) {
    // Critical boxes: as walls, some goal object alone cannot reach its goal (which proves the
    // whole puzzle unsolvable with them as walls).
    bool one_alone_blocked = false;
    std::vector<std::pair<Cell, Cell>> all{{puzzle.object, puzzle.goal}};
    for (const auto& g : puzzle.more_goals) all.emplace_back(g.object, g.goal);
    for (const auto& [object, goal] : all) {
      const CellPuzzle alone{puzzle.map, puzzle.agent, object, goal, puzzle.boxes, {}};
      one_alone_blocked = one_alone_blocked ||
                          solve_cell_puzzle(alone, BoxRule::AsWalls, p.solver_budget).status ==
                              CellSolution::Status::Unsolvable;
    }
    CHECK(one_alone_blocked);
  }
  CHECK_NOTHROW(check_initial_state(made.scene, "generated"));
}

}  // namespace

TEST_CASE("tight families: a scene is a function of the suite's parameters and its index",
          "[generator][tight]") {
  for (const Family family : {Family::Bays, Family::Maze, Family::Pockets}) {
    INFO(family_name(family));
    const GenerationParameters p = tight(family, 4, 1, 2);
    for (int i = 0; i < 4; ++i) {
      const auto a = generate_scene(p, i), b = generate_scene(p, i);
      REQUIRE(a);
      REQUIRE(b);
      CHECK(scene_to_text(a->scene) == scene_to_text(b->scene));
    }
    GenerationParameters other = p;
    other.seed = 12;
    CHECK(scene_to_text(generate_scene(other, 0)->scene) != scene_to_text(generate_scene(p, 0)->scene));
  }
}

TEST_CASE("tight families: the whole puzzle is certified with every goal object and box in place",
          "[generator][tight]") {
  for (const Family family : {Family::Bays, Family::Maze, Family::Pockets}) {
    GenerationParameters p = tight(family, 6, 1, 3);
    p.movables = {0, 2};
    p.min_manipulations = 6;
    for (int i = 0; i < p.count; ++i) {
      INFO(family_name(family) << " scene " << i);
      std::string why;
      const auto made = generate_scene(p, i, &why);
      INFO(why);
      REQUIRE(made);
      check_certificate(p, i, *made);
    }
  }
}

TEST_CASE("bays: a two-cell hall and one-cell dead-end bays, walls at the drawn share",
          "[generator][tight]") {
  const GenerationParameters p = tight(Family::Bays, 3, 1, 1);
  for (int i = 0; i < p.count; ++i) {
    const auto made = generate_scene(p, i);
    REQUIRE(made);
    const CellMap& map = made->puzzle.map;
    const double share = static_cast<double>(map.wall_count()) / map.cell_count();
    CHECK(share >= p.bays.wall_share.min - 0.05);
    CHECK(share <= p.bays.wall_share.max + 0.05);
    int dead_ends = 0, two_by_two = 0;
    for (Cell c = 0; c < map.cell_count(); ++c) {
      if (map.is_wall(c)) continue;
      dead_ends += free_neighbours(map, c) == 1;
      const int x = map.x(c), y = map.y(c);
      if (map.contains(x + 1, y + 1) && !map.is_wall(map.cell(x + 1, y)) && !map.is_wall(map.cell(x, y + 1)) &&
          !map.is_wall(map.cell(x + 1, y + 1)))
        ++two_by_two;
    }
    CHECK(dead_ends >= 1);   // the bays
    CHECK(two_by_two >= 1);  // the hall is two cells wide
  }
}

TEST_CASE("maze: one-cell corridors between nodes on every other cell, opened by a few halls",
          "[generator][tight]") {
  const GenerationParameters p = tight(Family::Maze, 3, 1, 1);
  for (int i = 0; i < p.count; ++i) {
    const auto made = generate_scene(p, i);
    REQUIRE(made);
    const CellMap& map = made->puzzle.map;
    // Off the halls, a cell with odd x and odd y is never free: corridors are one cell wide.
    int odd_odd_free = 0;
    for (int y = 1; y < map.height(); y += 2)
      for (int x = 1; x < map.width(); x += 2) odd_odd_free += !map.is_wall(map.cell(x, y));
    CHECK(odd_odd_free <= p.maze.halls.max);
    for (int y = 0; y < map.height(); y += 2)
      for (int x = 0; x < map.width(); x += 2) CHECK_FALSE(map.is_wall(map.cell(x, y)));
  }
}

TEST_CASE("pockets: goals stacked at a pocket's end, placed deepest first by the certificate",
          "[generator][tight]") {
  GenerationParameters p = tight(Family::Pockets, 4, 2, 2);
  p.movables = {0, 0};
  for (int i = 0; i < p.count; ++i) {
    INFO("scene " << i);
    const auto made = generate_scene(p, i);
    REQUIRE(made);
    const CellPuzzle& puzzle = made->puzzle;
    const CellMap& map = puzzle.map;
    const Cell g0 = puzzle.goal, g1 = puzzle.more_goals.at(0).goal;
    // The two goals are neighbours in a one-cell pocket, the deeper one its dead end.
    bool adjacent = false;
    for (int d = 0; d < 4; ++d) adjacent = adjacent || map.step(g0, d) == g1;
    REQUIRE(adjacent);
    const bool first_deeper = free_neighbours(map, g0) == 1;
    CHECK(free_neighbours(map, first_deeper ? g1 : g0) == 2);
    const CellSolution& s = made->solution;
    REQUIRE(s.arrival_order.size() == 2);
    CHECK(s.arrival_order[0] == (first_deeper ? 0 : 1));
  }
}

TEST_CASE("the difficulty floor refuses easy certificates", "[generator][tight]") {
  GenerationParameters p = tight(Family::Maze, 2, 1, 1);
  p.movables = {0, 0};
  p.min_manipulations = 12;
  for (int i = 0; i < p.count; ++i) {
    const auto made = generate_scene(p, i);
    REQUIRE(made);
    CHECK(made->solution.manipulations >= 12);
  }
  p.min_manipulations = 1000;
  p.attempts = 5;
  std::string why;
  CHECK_FALSE(generate_scene(p, 0, &why));
  CHECK(why.find("--min-manipulations") != std::string::npos);
}
