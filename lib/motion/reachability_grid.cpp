#include "motion/reachability_grid.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace segman {

ReachabilityGrid::ReachabilityGrid(const World& world, BodyMask passable, double cell)
    : origin_(world.scene().arena_min), cell_(cell) {
  if (!(cell > 0)) throw std::invalid_argument("ReachabilityGrid: cell must be positive");
  const Vec2 extent = world.scene().arena_max - world.scene().arena_min;
  nx_ = std::max(1, static_cast<int>(std::floor(extent.x() / cell)));
  ny_ = std::max(1, static_cast<int>(std::floor(extent.y() / cell)));
  const double radius = world.scene().agent.radius;
  label_.assign(static_cast<std::size_t>(nx_) * ny_, -1);
  std::vector<char> free(label_.size());
  for (int j = 0; j < ny_; ++j)
    for (int i = 0; i < nx_; ++i)
      free[j * nx_ + i] = !world.disc_collides(origin_ + cell_ * Vec2(i + 0.5, j + 0.5), radius,
                                               passable);
  // Flood fill, 4-connected (an 8-connected diagonal step could cut a wall's corner).
  std::vector<int> stack;
  for (int start = 0; start < static_cast<int>(label_.size()); ++start) {
    if (!free[start] || label_[start] >= 0) continue;
    label_[start] = components_;
    stack.push_back(start);
    while (!stack.empty()) {
      const int c = stack.back();
      stack.pop_back();
      const int i = c % nx_, j = c / nx_;
      const int neighbours[4][2] = {{i - 1, j}, {i + 1, j}, {i, j - 1}, {i, j + 1}};
      for (const auto& n : neighbours) {
        if (n[0] < 0 || n[0] >= nx_ || n[1] < 0 || n[1] >= ny_) continue;
        const int k = n[1] * nx_ + n[0];
        if (free[k] && label_[k] < 0) {
          label_[k] = components_;
          stack.push_back(k);
        }
      }
    }
    ++components_;
  }
}

std::vector<int> ReachabilityGrid::labels_near(const Vec2& p) const {
  const Vec2 g = (p - origin_) / cell_;
  const int ci = static_cast<int>(std::floor(g.x())), cj = static_cast<int>(std::floor(g.y()));
  std::vector<int> labels;
  for (int j = cj - 1; j <= cj + 1; ++j)
    for (int i = ci - 1; i <= ci + 1; ++i) {
      if (i < 0 || i >= nx_ || j < 0 || j >= ny_) continue;
      const int l = label_[j * nx_ + i];
      if (l >= 0 && std::find(labels.begin(), labels.end(), l) == labels.end()) labels.push_back(l);
    }
  return labels;
}

bool ReachabilityGrid::may_connect(const Vec2& a, const Vec2& b) const {
  const std::vector<int> la = labels_near(a), lb = labels_near(b);
  if (la.empty() || lb.empty()) return true;
  return std::any_of(la.begin(), la.end(), [&](int l) {
    return std::find(lb.begin(), lb.end(), l) != lb.end();
  });
}

}  // namespace segman
