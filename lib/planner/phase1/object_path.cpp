#include "planner/phase1/object_path.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace segman {

ObjectPath::ObjectPath(std::vector<Vec2> waypoints) : waypoints_(std::move(waypoints)) {
  if (waypoints_.empty()) throw std::invalid_argument("ObjectPath: empty path");
  arc_.assign(waypoints_.size(), 0.0);
  for (std::size_t i = 1; i < waypoints_.size(); ++i)
    arc_[i] = arc_[i - 1] + (waypoints_[i] - waypoints_[i - 1]).norm();
}

std::vector<double> ObjectPath::subgoal_arc_lengths(double spacing) const {
  const int segments = std::max(1, static_cast<int>(std::ceil(length() / spacing - 1e-9)));
  std::vector<double> s(segments + 1);
  for (int i = 0; i <= segments; ++i) s[i] = length() * i / segments;
  return s;
}

Vec2 ObjectPath::at(double s) const {
  if (s <= 0.0) return waypoints_.front();
  if (s >= length()) return waypoints_.back();
  const auto it = std::upper_bound(arc_.begin(), arc_.end(), s);
  const std::size_t i = static_cast<std::size_t>(it - arc_.begin());  // arc_[i-1] <= s < arc_[i]
  const double span = arc_[i] - arc_[i - 1];
  const double t = span > 0.0 ? (s - arc_[i - 1]) / span : 0.0;
  return waypoints_[i - 1] + t * (waypoints_[i] - waypoints_[i - 1]);
}

std::vector<Vec2> ObjectPath::between(double s0, double s1) const {
  std::vector<Vec2> out{at(s0)};
  for (std::size_t i = 0; i < waypoints_.size(); ++i)
    if (arc_[i] > s0 && arc_[i] < s1) out.push_back(waypoints_[i]);
  out.push_back(at(s1));
  return out;
}

}  // namespace segman
