// The lattice the procedural scene families are drawn on: a rectangle of square cells, each a
// wall or free. The goal object, the movable boxes, the goal and the agent's start sit at cell
// centres; a free cell is wide enough for the agent, a wall cell becomes (part of) a static box.
// Neighbourhood is 4-connected: two wall cells that touch only at a corner leave no gap a disc
// could pass, so diagonal steps between free cells exist only through a free side cell.
#pragma once

#include <cstdint>
#include <vector>

namespace segman::generator {

/// Index of a cell: x + y * width, x to the right (world +x), y upwards (world +y).
using Cell = int;
inline constexpr Cell kNoCell = -1;

class CellMap {
 public:
  CellMap(int width, int height);

  int width() const { return width_; }
  int height() const { return height_; }
  int cell_count() const { return width_ * height_; }

  Cell cell(int x, int y) const { return x + y * width_; }
  int x(Cell c) const { return c % width_; }
  int y(Cell c) const { return c / width_; }
  bool contains(int x, int y) const { return x >= 0 && y >= 0 && x < width_ && y < height_; }

  bool is_wall(Cell c) const { return wall_[static_cast<std::size_t>(c)] != 0; }
  void set_wall(Cell c, bool wall) { wall_[static_cast<std::size_t>(c)] = wall ? 1 : 0; }
  int wall_count() const;

  /// The neighbour of `c` one step in direction `d` (0 +x, 1 +y, 2 -x, 3 -y), or kNoCell outside.
  Cell step(Cell c, int d) const;

  /// Steps from `from` to every cell through free cells not in `blocked` (indexed by cell; may be
  /// empty); -1 where unreachable. `from` itself counts even if blocked.
  std::vector<int> distances(Cell from, const std::vector<std::uint8_t>& blocked = {}) const;

 private:
  int width_, height_;
  std::vector<std::uint8_t> wall_;
};

}  // namespace segman::generator
