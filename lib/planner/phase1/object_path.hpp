// The goal object's path X_aux (paper IV-A.2) and its subgoals at a granularity.
#pragma once

#include "scene/scene.hpp"

#include <vector>

namespace segman {

/// A dense waypoint path of a body's origin with its arc-length parametrisation.
class ObjectPath {
 public:
  explicit ObjectPath(std::vector<Vec2> waypoints);

  const std::vector<Vec2>& waypoints() const { return waypoints_; }
  double length() const { return arc_.back(); }

  /// Arc lengths of the subgoals when the path is resampled with at most `spacing` between
  /// consecutive subgoals (evenly spread): 0 first, length() last.
  std::vector<double> subgoal_arc_lengths(double spacing) const;
  /// The point at arc length s (clamped to the path).
  Vec2 at(double s) const;
  /// The sub-polyline from arc length s0 to s1: at(s0), the waypoints strictly between, at(s1).
  std::vector<Vec2> between(double s0, double s1) const;

 private:
  std::vector<Vec2> waypoints_;
  std::vector<double> arc_;  ///< arc_[i] = length up to waypoints_[i]
};

}  // namespace segman
