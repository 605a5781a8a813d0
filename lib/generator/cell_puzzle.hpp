// The generator's certificate: a cell-level push-and-pull puzzle solved exactly (A*), cheap
// enough to run on every candidate scene. It is the discrete shadow of the continuous task: the
// agent walks between free cells, and moves the goal object or a box one cell by pushing it
// (stepping into its cell, which moves it one cell on) or pulling it (stepping away from it, which
// drags it into the agent's old cell) — the two carries a pick-and-place can make in a corridor
// one cell wide. Every move is reversible, so the puzzle is solvable exactly when the goal state
// is connected to the start.
//
// A state is (the agent's free region, the object's cell, the box cells): the agent's walk inside
// its region costs nothing, so only pushes and pulls are counted, and the search runs over them
// with the object's wall-only distance to the goal as an admissible heuristic.
#pragma once

#include "generator/cell_map.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace segman::generator {

struct CellPuzzle {
  CellMap map;
  Cell agent = kNoCell;
  Cell object = kNoCell;
  Cell goal = kNoCell;
  std::vector<Cell> boxes;  ///< the movable obstacles
  /// Further goal objects and their goals (a multi-object scene, `--goals`). solve_cell_puzzle
  /// ignores them; solve_whole_puzzle moves them all (families.hpp says which family uses which).
  struct ObjectGoalCells {
    Cell object = kNoCell;
    Cell goal = kNoCell;
  };
  std::vector<ObjectGoalCells> more_goals;
};

/// What the boxes are in a solve: absent (the relaxed task), fixed walls (are they critical?), or
/// movable like the goal object (the task itself).
enum class BoxRule { Removed, AsWalls, Movable };

struct CellSolution {
  enum class Status { Solved, Unsolvable, BudgetExhausted };
  Status status = Status::Unsolvable;
  int manipulations = 0;  ///< pushes and pulls of the solution found (see the solvers)
  int object_moves = 0;   ///< of them, moves of a goal object
  int box_moves = 0;      ///< of them, moves of a box
  int expanded = 0;       ///< states expanded
  std::vector<Cell> object_route;     ///< the goal object's cells, start to goal
  std::vector<std::uint8_t> visited;  ///< per cell: 1 where the agent or a moved body passes
  /// The goal objects (0 the puzzle's object, 1 + i its more_goals[i]) in the order they last
  /// arrive on their goals: the placement order the solution found.
  std::vector<int> arrival_order;
  bool solved() const { return status == Status::Solved; }
};

/// A puzzle drawn as text, top row first (y up): '#' wall, '.' free, 'A' the agent, 'O' the goal
/// object, 'G' the goal, 'B' a box. Hand-made puzzles and regression scenes are written so.
/// Throws std::invalid_argument for ragged rows, an unknown character, or a missing or repeated
/// A, O or G.
CellPuzzle cell_puzzle_from_rows(const std::vector<std::string>& rows);

/// Solves `puzzle` with its boxes as `rule` says, expanding at most `max_expansions` states, by
/// A* with the object's wall-only distance to the goal as the bound. The further goal objects
/// (more_goals) are not in it: it moves the first one only.
CellSolution solve_cell_puzzle(const CellPuzzle& puzzle, BoxRule rule, int max_expansions);

/// Solves the whole puzzle: every goal object (the first and more_goals) a movable body that must
/// end on its own goal, together; the boxes as `rule` says. With no more_goals it has
/// solve_cell_puzzle's status and count (within the budget).
///
/// Its bound is tighter than solve_cell_puzzle's: the sum over the goal objects of each one's
/// fewest moves *alone* (walls only, every other body removed) from its cell and the side of it
/// the agent is on, a table per goal made once per solve by a breadth-first search over (cell,
/// agent side). It counts the regrasps a corner or a one-cell corridor forces, and a state where
/// some object alone can no longer reach its goal is dropped. It is admissible (removing bodies
/// only frees cells) and consistent (a move changes one object's term by at most one), and a
/// state reached again more cheaply is opened again, so the count is the fewest pushes and pulls.
/// solve_cell_puzzle keeps the first way found to a state, as the committed suites of the grid,
/// rooms and large families were certified; its count is at least the fewest.
CellSolution solve_whole_puzzle(const CellPuzzle& puzzle, BoxRule rule, int max_expansions);

}  // namespace segman::generator
