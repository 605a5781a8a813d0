// Waypoint paths (polylines of positions) and their arc length: lengths, densification of
// Bi-RRT paths, evenly spaced resampling for the initial trajectories of the k-order problems
// (the velocity cost makes evenly spaced steps optimal on a straight path), and points and
// pieces by arc length (subgoals along an object path, windows of path smoothing). Shared by
// motion, optimization and the planner; the validator keeps its own arithmetic on purpose, so
// that it shares no code with what it checks.
#pragma once

#include "scene/scene.hpp"

#include <vector>

namespace segman {


/// Total Euclidean length of the polyline.
double path_length(const std::vector<Vec2>& path);

/// The same polyline with points inserted evenly on every segment longer than `max_step`, so that
/// no two consecutive points are farther apart than max_step. The original points are kept.
/// max_step <= 0 returns the path unchanged.
std::vector<Vec2> densify(const std::vector<Vec2>& path, double max_step);

/// A polyline (at least one point) and the arc length at each of its vertices.
class ArcLengthPolyline {
 public:
  explicit ArcLengthPolyline(std::vector<Vec2> points);

  double length() const { return arc_.back(); }
  /// The point at arc length s, clamped to [0, length()]; the last vertex exactly at length().
  Vec2 at(double s) const;
  /// The part after arc length `from` up to `to` (from < to): the vertices strictly between
  /// them, then at(to). Appended to a path ending at at(from), it follows this polyline exactly.
  std::vector<Vec2> between(double from, double to) const;

 private:
  std::vector<Vec2> points_;
  std::vector<double> arc_;  ///< cumulative length at each vertex
};

/// `segments` + 1 points evenly spaced by arc length along `polyline` (at least one point),
/// starting at its first point and ending at its last. A zero-length polyline gives copies of
/// its point.
std::vector<Vec2> resample_polyline(const std::vector<Vec2>& polyline, int segments);

}  // namespace segman
