#include "manipulation_plan/polyline.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

namespace segman {


double path_length(const std::vector<Vec2>& polyline) {
  double length = 0.0;
  for (std::size_t i = 1; i < polyline.size(); ++i) {
    length += (polyline[i] - polyline[i - 1]).norm();
  }
  return length;
}

ArcLengthPolyline::ArcLengthPolyline(std::vector<Vec2> points) : points_(std::move(points)) {
  if (points_.empty()) throw std::invalid_argument("ArcLengthPolyline: needs a point");
  arc_.assign(points_.size(), 0.0);
  for (std::size_t i = 1; i < points_.size(); ++i) {
    arc_[i] = arc_[i - 1] + (points_[i] - points_[i - 1]).norm();
  }
}

Vec2 ArcLengthPolyline::at(double s) const {
  if (s >= length()) return points_.back();
  if (s <= 0.0) return points_.front();
  // The edge [i - 1, i] with arc_[i - 1] <= s < arc_[i].
  const std::size_t i =
      static_cast<std::size_t>(std::upper_bound(arc_.begin(), arc_.end(), s) - arc_.begin());
  const double span = arc_[i] - arc_[i - 1];
  const double t = span > 0.0 ? (s - arc_[i - 1]) / span : 0.0;
  return (1.0 - t) * points_[i - 1] + t * points_[i];
}

std::vector<Vec2> ArcLengthPolyline::between(double from, double to) const {
  std::vector<Vec2> part;
  for (std::size_t i = 0; i < points_.size(); ++i) {
    if (arc_[i] > from && arc_[i] < to) part.push_back(points_[i]);
  }
  part.push_back(at(to));
  return part;
}

std::vector<Vec2> resample_polyline(const std::vector<Vec2>& polyline, int segments) {
  if (segments < 1) throw std::invalid_argument("resample_polyline: at least one segment");
  const ArcLengthPolyline path(polyline);
  std::vector<Vec2> points;
  points.reserve(static_cast<std::size_t>(segments) + 1);
  for (int k = 0; k <= segments; ++k) points.push_back(path.at(path.length() * k / segments));
  points.back() = polyline.back();  // exactly, whatever the rounding of length * k / segments
  return points;
}

std::vector<Vec2> densify(const std::vector<Vec2>& path, double max_step) {
  if (max_step <= 0 || path.size() < 2) return path;
  std::vector<Vec2> dense{path.front()};
  for (std::size_t i = 1; i < path.size(); ++i) {
    const Vec2 delta = path[i] - path[i - 1];
    const int pieces = std::max(1, static_cast<int>(std::ceil(delta.norm() / max_step)));
    for (int k = 1; k < pieces; ++k)
      dense.push_back(path[i - 1] + delta * (static_cast<double>(k) / pieces));
    dense.push_back(path[i]);
  }
  return dense;
}

}  // namespace segman
