#include "motion/reachability_grid.hpp"

#include "motion/free_space.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace segman {

namespace {

/// Cells of side `cell` over the arena of `world`, nx x ny; every cell whose centre the agent disc
/// penetrates nothing at, `ignore` bodies ignored, marked free.
std::vector<char> free_cells_of(const World& world, double cell, BodyMask ignore, int& nx,
                                int& ny) {
  if (!(cell > 0)) throw std::invalid_argument("ReachabilityGrid: cell must be positive");
  const Vec2 origin = world.scene().arena_min;
  const Vec2 extent = world.scene().arena_max - origin;
  nx = std::max(1, static_cast<int>(std::floor(extent.x() / cell)));
  ny = std::max(1, static_cast<int>(std::floor(extent.y() / cell)));
  const double radius = world.scene().agent.radius;
  std::vector<char> free(static_cast<std::size_t>(nx) * ny);
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i)
      free[j * nx + i] =
          !world.disc_collides(origin + cell * Vec2(i + 0.5, j + 0.5), radius, ignore);
  return free;
}

}  // namespace

AgentWallRaster::AgentWallRaster(const World& world, double cell)
    : cell_(cell), free_(free_cells_of(world, cell, ~BodyMask{0}, nx_, ny_)) {}

ReachabilityGrid::ReachabilityGrid(const World& world, BodyMask passable, double cell)
    : origin_(world.scene().arena_min), cell_(cell) {
  // One check per cell against walls and bodies at once: a one-off grid has no wall raster to
  // reuse, and building one would check the cells near bodies twice.
  label(free_cells_of(world, cell, passable, nx_, ny_));
}

ReachabilityGrid::ReachabilityGrid(const World& world, BodyMask passable,
                                   const AgentWallRaster& walls)
    : origin_(world.scene().arena_min), cell_(walls.cell_), nx_(walls.nx_), ny_(walls.ny_) {
  const double radius = world.scene().agent.radius;
  std::vector<char> free = walls.free_;
  // A wall-free cell changes only where the disc can reach a body that is not passable: within
  // the body's bounding box grown by the radius (and a cell, for the collision shapes' own
  // rounding). Those cells get the whole check again.
  std::vector<char> near(free.size(), 0);
  for (int b = 0; b < world.body_count(); ++b) {
    if (passable & body_bit(b)) continue;
    const Vec2 origin = world.body_position(b);
    for (const NamedBox& part : world.scene().bodies[b].parts) {
      // A turned part: its bounding box, a superset of the cells it can change (each gets the
      // World's exact check).
      const RoundedBox box = axis_aligned_cover(part_at(part, origin));
      const Vec2 reach = box.size / 2.0 + Vec2::Constant(radius + cell_);
      const Vec2 lo = (box.center - reach - origin_) / cell_;
      const Vec2 hi = (box.center + reach - origin_) / cell_;
      // Cell (i, j) has its centre at i + 0.5: the cells whose centres lie in [lo, hi].
      const int i0 = std::max(0, static_cast<int>(std::floor(lo.x() - 0.5)));
      const int j0 = std::max(0, static_cast<int>(std::floor(lo.y() - 0.5)));
      const int i1 = std::min(nx_ - 1, static_cast<int>(std::ceil(hi.x() - 0.5)));
      const int j1 = std::min(ny_ - 1, static_cast<int>(std::ceil(hi.y() - 0.5)));
      for (int j = j0; j <= j1; ++j)
        for (int i = i0; i <= i1; ++i) near[j * nx_ + i] = 1;
    }
  }
  for (int j = 0; j < ny_; ++j)
    for (int i = 0; i < nx_; ++i) {
      const int c = j * nx_ + i;
      if (free[c] && near[c])
        free[c] = !world.disc_collides(origin_ + cell_ * Vec2(i + 0.5, j + 0.5), radius, passable);
    }
  label(free);
}

void ReachabilityGrid::label(const std::vector<char>& free) {
  label_.assign(free.size(), -1);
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

long ReachabilityGrid::free_cells() const {
  return static_cast<long>(
      std::count_if(label_.begin(), label_.end(), [](int l) { return l >= 0; }));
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

const AgentWallRaster& CachedReachability::walls(const World& world) {
  if (!walls_) walls_.emplace(world, cell_);
  return *walls_;
}

const ReachabilityGrid& CachedReachability::grid(const World& world) {
  std::vector<Vec2> bodies = world.configuration(Vec2::Zero()).bodies;
  if (!grid_ || bodies_ != bodies) {
    grid_.emplace(world, 0, walls(world));
    bodies_ = std::move(bodies);
  }
  return *grid_;
}

ReachabilityGrid CachedReachability::grid_without(const World& world, BodyMask passable) {
  return ReachabilityGrid(world, passable, walls(world));
}

}  // namespace segman
