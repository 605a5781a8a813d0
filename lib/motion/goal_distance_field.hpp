// How far a body's origin has to travel to a target through the static geometry: the free-space
// distance of every grid cell to the target, so that a planner (the Levit et al. ICRA 2024
// baselines) can rank positions of an object by their progress towards its goal instead of by
// the straight-line distance, which a wall between them makes meaningless.
//
// The body is sampled translated (nothing rotates) at cell centres, so the field is the shortest
// path over 8-connected free cells: it overestimates the Euclidean length of a free straight line
// by up to 8.2 % (sqrt(4 - 2 sqrt(2)) at 22.5 degrees), exact along the axes and diagonals.
#pragma once

#include "world/world.hpp"

#include <vector>

namespace segman {

class GoalDistanceField {
 public:
  /// Free cells: body `body` placed with its origin at the cell centre does not collide
  /// (World::body_collides with `ignore`, tolerance 0) with the World as it is now. Dijkstra from
  /// the target over 8-connected free cells (axis step 1 cell, diagonal step sqrt(2) cells; a
  /// diagonal step only where both cells beside it are free too, so a path never squeezes
  /// between two blocked cells touching at a corner). The target's own cell may be blocked at
  /// cell-centre precision: the search starts from every free cell of the 3 x 3 block around the
  /// target, each at its Euclidean distance to the target. Throws std::invalid_argument for a
  /// non-positive cell or a body index out of range.
  GoalDistanceField(const World& world, int body, BodyMask ignore, const Vec2& target, double cell);

  /// Distance from p to the target along free cells: the least, over the free cells of the 3 x 3
  /// block around p's cell that the search reached, of the cell's distance plus |p - its centre|
  /// (the best continuation rather than the nearest cell's, which could be cut off from the
  /// target while a neighbour is not). Like the grid metric, it tends to overestimate the free
  /// path's length; near a target whose own cell is blocked it counts the way to the nearest
  /// free cell centre and back (the target itself gets twice that). +infinity when no such cell
  /// exists, e.g. p outside the arena, inside an obstacle grown by the body, or where the target
  /// cannot be reached from.
  double distance(const Vec2& p) const;

  /// The target the field was built for.
  const Vec2& target() const { return target_; }
  /// Grid cell side (metres).
  double cell() const { return cell_; }

 private:
  Vec2 origin_;
  double cell_;
  Vec2 target_;
  int nx_ = 0, ny_ = 0;
  std::vector<double> distance_;  ///< per cell: +infinity when blocked or unreached
};

}  // namespace segman
