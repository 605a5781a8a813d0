#include "generator/cell_map.hpp"

#include <algorithm>
#include <deque>
#include <stdexcept>

namespace segman::generator {

CellMap::CellMap(int width, int height)
    : width_(width), height_(height), wall_(static_cast<std::size_t>(width * height), 0) {
  if (width <= 0 || height <= 0) throw std::invalid_argument("CellMap: empty lattice");
}

int CellMap::wall_count() const {
  return static_cast<int>(std::count(wall_.begin(), wall_.end(), std::uint8_t{1}));
}

Cell CellMap::step(Cell c, int d) const {
  static constexpr int kDx[4] = {1, 0, -1, 0};
  static constexpr int kDy[4] = {0, 1, 0, -1};
  const int nx = x(c) + kDx[d], ny = y(c) + kDy[d];
  return contains(nx, ny) ? cell(nx, ny) : kNoCell;
}

std::vector<int> CellMap::distances(Cell from, const std::vector<std::uint8_t>& blocked) const {
  std::vector<int> dist(static_cast<std::size_t>(cell_count()), -1);
  const auto open = [&](Cell c) {
    return !is_wall(c) && (blocked.empty() || !blocked[static_cast<std::size_t>(c)]);
  };
  std::deque<Cell> queue{from};
  dist[static_cast<std::size_t>(from)] = 0;
  while (!queue.empty()) {
    const Cell c = queue.front();
    queue.pop_front();
    for (int d = 0; d < 4; ++d) {
      const Cell n = step(c, d);
      if (n == kNoCell || dist[static_cast<std::size_t>(n)] >= 0 || !open(n)) continue;
      dist[static_cast<std::size_t>(n)] = dist[static_cast<std::size_t>(c)] + 1;
      queue.push_back(n);
    }
  }
  return dist;
}

}  // namespace segman::generator
