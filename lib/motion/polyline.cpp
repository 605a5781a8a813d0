#include "motion/polyline.hpp"

#include <algorithm>
#include <cmath>

namespace segman {

double path_length(const std::vector<Vec2>& path) {
  double length = 0.0;
  for (std::size_t i = 1; i < path.size(); ++i) length += (path[i] - path[i - 1]).norm();
  return length;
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
