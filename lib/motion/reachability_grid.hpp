// A coarse answer to "can the agent get from a to b?" before a Bi-RRT query is paid for: the
// agent's free space sampled on a grid and split into 4-connected components. A query whose
// endpoints lie in different components almost surely has no path (only a passage narrower than
// a cell could join them), so a planner skips the Bi-RRT there, which otherwise spends its whole
// sample budget (tens of milliseconds) proving nothing. When the grid says "maybe", the Bi-RRT
// decides: the grid never makes a path, it only saves hopeless searches.
#pragma once

#include "world/world.hpp"

#include <cstdint>
#include <vector>

namespace segman {

class ReachabilityGrid {
 public:
  /// Samples the agent disc (scene agent radius) against the World as it is now, `passable`
  /// bodies ignored, at the centres of square cells of side `cell` over the arena.
  ReachabilityGrid(const World& world, BodyMask passable, double cell);

  /// False when every free cell around `a` (its own and the 8 neighbouring ones) is in another
  /// component than every free cell around `b`; true otherwise, including when either point has
  /// no free cell around it (the grid cannot tell).
  bool may_connect(const Vec2& a, const Vec2& b) const;

  /// Number of 4-connected components of free cells.
  int components() const { return components_; }

 private:
  std::vector<int> labels_near(const Vec2& p) const;

  Vec2 origin_;
  double cell_;
  int nx_ = 0, ny_ = 0;
  std::vector<std::int32_t> label_;  ///< per cell: -1 blocked, else its component
  int components_ = 0;
};

}  // namespace segman
