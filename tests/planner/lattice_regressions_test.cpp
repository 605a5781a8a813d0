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

/// Solves the drawing for every seed; each plan must move a box.
void require_solved_moving_a_box(const std::string& name, const std::vector<std::string>& rows,
                                 std::initializer_list<std::uint64_t> seeds) {
  for (const std::uint64_t seed : seeds) {
    const Plan plan = solve(name, rows, seed);
    CHECK(test::obstacle_transfers(plan, test::lattice_scene(name, rows)) >= 1);
  }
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
  require_solved_moving_a_box("doorway-box", rows, {1, 2, 4});
}

TEST_CASE("the goal object in front of the only box to move: Phase II sets it aside first",
          "[planner][segman][lattice]") {
  // The box closes the doorway to the goal's room; the goal object stands against it, and the
  // agent enters the room from below, under the goal object. Every side of the box the agent
  // could push from is behind the goal object, so Phase II found no object of {box} reachable and
  // dropped the only node; it now relocates the goal object out of the way, then the box.
  const std::vector<std::string> rows{"...#...",
                                      "..OB.G.",
                                      "...#...",
                                      "##.####",
                                      "..A...."};
  require_solved_moving_a_box("goal-object-in-the-way", rows, {1, 2, 3});
}

TEST_CASE("a carry that plugs the way home with the object: the agent pushes it on from behind",
          "[planner][segman][lattice]") {
  // The goal object must go up through the one-cell door the box closes. Carried along the
  // bottom corridor, it plugs the corridor the agent came down, so the agent has no way back to
  // where it started; Phase I refused every such carry as shutting the agent in, although the
  // agent could still get round behind the object and push it on, until its outer iterations
  // were spent. (Cut from a generated grid scene that failed so.)
  const std::vector<std::string> rows{"#....A...#..#",
                                      "#..#G........",
                                      ".###B##......",
                                      ".....#..#...#",
                                      ".#.O.#...##.."};
  require_solved_moving_a_box("object-plugs-the-way-home", rows, {1, 2, 3});
}

TEST_CASE("stuck at the exit of the only doorway, a box above: Phase II makes room there",
          "[planner][segman][lattice]") {
  // The generated rooms-019 (drawn below). The goal object goes up through the one doorway into
  // the goal's room, two boxes out of its way first; at the exit it gets stuck, because the box
  // right above leaves the agent no way round it. No route avoids the exit, so Phase II found no
  // subset to move, or re-selected the node that set the goal object aside instead of its
  // children that moved the box, and every restart repeated that until the deadline
  // (BlockedPathQuery: PathClearance::RoomAtStuckPlaces).
  //   ..##.#.......
  //   .....B.BG....
  //   ...#......#..
  //   #####B#######
  //   ...#.BO..A...
  //   ...#.........      (and two more rooms below)
  const Scene scene = test::task("generated/rooms-019");
  for (const std::uint64_t seed : {1, 2}) {
    SegmanPlanner planner;
    CHECK(test::obstacle_transfers(test::solved_plan(planner, scene, seed), scene) >= 1);
  }
}

TEST_CASE("a box in the goal's dead-end corridor of a maze: moved where the agent can still get round",
          "[planner][segman][lattice][regrasp_route]") {
  // The generated maze-001 (scenes/tight), drawn: the box B stands between the goal G and the
  // corridor's only junction. The goal object must come up the junction's column and turn west,
  // which the agent can only do from the east, walking round through the maze. Every relocation
  // of the LOG's candidates left the box in that corridor or in the agent's way round: Phase II
  // cleared the object's path, Phase I could never follow it (the parent build gave up or ran
  // into the deadline at every seed tried). Now Phase II's termination asks for a regrasp-aware
  // route, and relocations along the box's own route carry it out of the way.
  const std::vector<std::string> rows{".....#.......",
                                      ".#########.#.",
                                      ".#GB.......#.",
                                      ".###.#####A#.",
                                      ".....#.....#.",
                                      "...###.#.###.",
                                      ".O.#...#.....",
                                      ".###.#######.",
                                      ".....#.......",
                                      ".#.###.#####.",
                                      ".#.........#.",
                                      ".#####.#.#.#.",
                                      ".......#.#..."};
  require_solved_moving_a_box("maze-dead-end-corridor", rows, {1});
}
