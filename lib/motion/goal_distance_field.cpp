#include "motion/goal_distance_field.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <queue>
#include <stdexcept>
#include <string>
#include <utility>

namespace segman {

namespace {
constexpr double kInfinity = std::numeric_limits<double>::infinity();
}  // namespace

GoalDistanceField::GoalDistanceField(const World& world, int body, BodyMask ignore,
                                     const Vec2& target, double cell)
    : origin_(world.scene().arena_min), cell_(cell), target_(target) {
  if (!(cell > 0)) throw std::invalid_argument("GoalDistanceField: cell must be positive");
  if (body < 0 || body >= world.body_count())
    throw std::invalid_argument("GoalDistanceField: no body " + std::to_string(body));
  const Vec2 extent = world.scene().arena_max - world.scene().arena_min;
  nx_ = std::max(1, static_cast<int>(std::floor(extent.x() / cell)));
  ny_ = std::max(1, static_cast<int>(std::floor(extent.y() / cell)));
  const auto centre = [&](int i, int j) -> Vec2 {
    return origin_ + cell_ * Vec2(i + 0.5, j + 0.5);
  };
  std::vector<char> free(static_cast<std::size_t>(nx_) * ny_);
  for (int j = 0; j < ny_; ++j)
    for (int i = 0; i < nx_; ++i)
      free[static_cast<std::size_t>(j) * nx_ + i] =
          !world.body_collides(body, centre(i, j), ignore, 0.0);
  const auto is_free = [&](int i, int j) {
    return i >= 0 && i < nx_ && j >= 0 && j < ny_ && free[static_cast<std::size_t>(j) * nx_ + i];
  };

  distance_.assign(free.size(), kInfinity);
  using Entry = std::pair<double, int>;  // (distance, cell)
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> queue;
  const Vec2 g = (target - origin_) / cell_;
  const bool representable = std::abs(g.x()) < 1e9 && std::abs(g.y()) < 1e9;  // no int overflow
  const int ti = representable ? static_cast<int>(std::floor(g.x())) : -2;
  const int tj = representable ? static_cast<int>(std::floor(g.y())) : -2;
  for (int j = tj - 1; j <= tj + 1; ++j)
    for (int i = ti - 1; i <= ti + 1; ++i) {
      if (!is_free(i, j)) continue;
      const int k = j * nx_ + i;
      distance_[k] = (centre(i, j) - target).norm();
      queue.emplace(distance_[k], k);
    }
  const double diagonal = std::sqrt(2.0) * cell_;
  while (!queue.empty()) {
    const auto [d, k] = queue.top();
    queue.pop();
    if (d > distance_[k]) continue;  // a stale entry
    const int i = k % nx_, j = k / nx_;
    for (int dj = -1; dj <= 1; ++dj)
      for (int di = -1; di <= 1; ++di) {
        if ((di == 0 && dj == 0) || !is_free(i + di, j + dj)) continue;
        const bool is_diagonal = di != 0 && dj != 0;
        if (is_diagonal && !(is_free(i + di, j) && is_free(i, j + dj))) continue;
        const int n = (j + dj) * nx_ + (i + di);
        const double through = d + (is_diagonal ? diagonal : cell_);
        if (through < distance_[n]) {
          distance_[n] = through;
          queue.emplace(through, n);
        }
      }
  }
}

double GoalDistanceField::distance(const Vec2& p) const {
  const Vec2 g = (p - origin_) / cell_;
  if (!(std::abs(g.x()) < 1e9 && std::abs(g.y()) < 1e9)) return kInfinity;  // no int overflow
  const int ci = static_cast<int>(std::floor(g.x())), cj = static_cast<int>(std::floor(g.y()));
  double best = kInfinity;
  for (int j = cj - 1; j <= cj + 1; ++j)
    for (int i = ci - 1; i <= ci + 1; ++i) {
      if (i < 0 || i >= nx_ || j < 0 || j >= ny_) continue;
      const double d = distance_[static_cast<std::size_t>(j) * nx_ + i];
      if (d < kInfinity)
        best = std::min(best, d + (p - (origin_ + cell_ * Vec2(i + 0.5, j + 0.5))).norm());
    }
  return best;
}

}  // namespace segman
