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

ReachabilityGrid::ReachabilityGrid(const Vec2& origin, double cell, int nx, int ny,
                                   const std::vector<char>& free)
    : origin_(origin), cell_(cell), nx_(nx), ny_(ny) {
  if (free.size() != static_cast<std::size_t>(nx) * ny)
    throw std::invalid_argument("ReachabilityGrid: the raster has not nx * ny cells");
  label(free);
}

BodyPlaceReachability::BodyPlaceReachability(const World& world, int body, double cell,
                                             BodyMask passable)
    : origin_(world.scene().arena_min),
      cell_(cell),
      body_start_(world.body_position(body)),
      free_(free_cells_of(world, cell, body_bit(body) | passable, nx_, ny_)) {
  // The stencil: every cell within the body's bounding box grown by the agent radius whose disc
  // penetrates the body where it is now (the body's own cell is offset (0, 0)).
  const double radius = world.scene().agent.radius;
  const auto [bi, bj] = body_cell(body_start_);
  for (const NamedBox& part : world.scene().bodies[body].parts) {
    const RoundedBox box = axis_aligned_cover(part_at(part, body_start_));
    const Vec2 reach = box.size / 2.0 + Vec2::Constant(radius + cell_);
    const Vec2 lo = (box.center - reach - origin_) / cell_;
    const Vec2 hi = (box.center + reach - origin_) / cell_;
    for (int j = static_cast<int>(std::floor(lo.y())); j <= static_cast<int>(std::ceil(hi.y())); ++j)
      for (int i = static_cast<int>(std::floor(lo.x())); i <= static_cast<int>(std::ceil(hi.x())); ++i) {
        const Vec2 centre = origin_ + cell_ * Vec2(i + 0.5, j + 0.5);
        if (world.disc_body_distance(centre, radius, body).distance < 0.0 &&
            std::find(stencil_.begin(), stencil_.end(), std::make_pair(i - bi, j - bj)) ==
                stencil_.end())
          stencil_.emplace_back(i - bi, j - bj);
      }
  }
  reach_ = static_cast<int>(std::ceil(4.0 * radius / cell_)) + 1;
  without_body_.emplace(origin_, cell_, nx_, ny_, free_);
}

std::pair<int, int> BodyPlaceReachability::body_cell(const Vec2& place) const {
  const Vec2 shift = (place - body_start_) / cell_;
  const Vec2 g0 = (body_start_ - origin_) / cell_;
  return {static_cast<int>(std::floor(g0.x())) + static_cast<int>(std::lround(shift.x())),
          static_cast<int>(std::floor(g0.y())) + static_cast<int>(std::lround(shift.y()))};
}

std::vector<std::uint32_t> BodyPlaceReachability::links_with_body_at(
    const Vec2& place, const std::vector<Vec2>& points) const {
  const int n = static_cast<int>(points.size());
  if (n > 32) throw std::invalid_argument("BodyPlaceReachability: more than 32 points");
  const auto [bi, bj] = body_cell(place);
  // The window: the stencil's cells and reach_ more on every side, clipped to the arena.
  int lo_i = bi, hi_i = bi, lo_j = bj, hi_j = bj;
  for (const auto& [di, dj] : stencil_) {
    lo_i = std::min(lo_i, bi + di), hi_i = std::max(hi_i, bi + di);
    lo_j = std::min(lo_j, bj + dj), hi_j = std::max(hi_j, bj + dj);
  }
  lo_i = std::max(0, lo_i - reach_), hi_i = std::min(nx_ - 1, hi_i + reach_);
  lo_j = std::max(0, lo_j - reach_), hi_j = std::min(ny_ - 1, hi_j + reach_);
  const int wx = hi_i - lo_i + 1, wy = hi_j - lo_j + 1;
  std::vector<char> free(static_cast<std::size_t>(std::max(0, wx * wy)), 0);
  for (int j = 0; j < wy; ++j)
    for (int i = 0; i < wx; ++i) free[j * wx + i] = free_[(lo_j + j) * nx_ + lo_i + i];
  for (const auto& [di, dj] : stencil_) {
    const int i = bi + di - lo_i, j = bj + dj - lo_j;
    if (i >= 0 && i < wx && j >= 0 && j < wy) free[j * wx + i] = 0;
  }
  const Vec2 window_origin = origin_ + cell_ * Vec2(lo_i, lo_j);
  const ReachabilityGrid window(window_origin, cell_, wx, wy, free);
  std::vector<std::vector<int>> in_window(n), in_arena(n);
  for (int k = 0; k < n; ++k) {
    in_window[k] = window.labels_near(points[k]);
    in_arena[k] = without_body_->labels_near(points[k]);
  }
  const auto share = [](const std::vector<int>& a, const std::vector<int>& b) {
    return std::any_of(a.begin(), a.end(),
                       [&](int l) { return std::find(b.begin(), b.end(), l) != b.end(); });
  };
  std::optional<ReachabilityGrid> whole;
  std::vector<std::uint32_t> links(n, 0);
  for (int a = 0; a < n; ++a)
    for (int b = a + 1; b < n; ++b) {
      bool joined;
      if (share(in_window[a], in_window[b])) {
        joined = true;
      } else if (!in_arena[a].empty() && !in_arena[b].empty() &&
                 !share(in_arena[a], in_arena[b])) {
        joined = false;
      } else {
        if (!whole) whole.emplace(with_body_at(place));
        joined = whole->may_connect(points[a], points[b]);
      }
      if (joined) {
        links[a] |= 1u << b;
        links[b] |= 1u << a;
      }
    }
  return links;
}

ReachabilityGrid BodyPlaceReachability::with_body_at(const Vec2& place) const {
  const auto [bi, bj] = body_cell(place);
  std::vector<char> free = free_;
  for (const auto& [di, dj] : stencil_) {
    const int i = bi + di, j = bj + dj;
    if (i >= 0 && i < nx_ && j >= 0 && j < ny_) free[j * nx_ + i] = 0;
  }
  return ReachabilityGrid(origin_, cell_, nx_, ny_, free);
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
