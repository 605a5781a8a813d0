#include "motion/bottlenecks.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <tuple>

namespace segman {

namespace {

/// The probe disc of the distance queries (a disc of radius 0 is no Box2D shape); its radius is
/// added back.
constexpr double kProbeRadius = 1e-4;
constexpr double kInfinity = std::numeric_limits<double>::infinity();

/// The clearance field on the grid: +infinity where nothing lies within the query margin,
/// <= 0 inside an obstacle.
struct ClearanceGrid {
  Vec2 origin;
  double cell = 0.0;
  double flat = 0.0;  ///< clearances closer than this are equal
  int nx = 0, ny = 0;
  std::vector<double> c;

  Vec2 centre(int i, int j) const { return origin + cell * Vec2(i + 0.5, j + 0.5); }
  Vec2 centre(int k) const { return centre(k % nx, k / nx); }
  /// Outside the grid counts as an obstacle, like the arena's edge.
  double at(int i, int j) const {
    return i < 0 || i >= nx || j < 0 || j >= ny ? 0.0 : c[static_cast<std::size_t>(j) * nx + i];
  }
};

ClearanceGrid clearance_grid(const World& world, BodyMask ignore, const BottleneckParameters& p) {
  ClearanceGrid grid;
  const Scene& scene = world.scene();
  grid.origin = scene.arena_min;
  grid.cell = p.cell;
  grid.flat = p.flat_tolerance_in_cells * p.cell;
  const Vec2 extent = scene.arena_max - scene.arena_min;
  grid.nx = std::max(1, static_cast<int>(std::floor(extent.x() / p.cell)));
  grid.ny = std::max(1, static_cast<int>(std::floor(extent.y() / p.cell)));
  grid.c.assign(static_cast<std::size_t>(grid.nx) * grid.ny, kInfinity);
  // The tests only compare c around a cell with c <= max_clearance, to tell equal (within
  // `flat`) from larger; a value beyond this margin is larger either way, so +infinity will do.
  const double margin = p.max_clearance + grid.flat + p.cell;
  std::vector<Proximity> near;
  for (int j = 0; j < grid.ny; ++j)
    for (int i = 0; i < grid.nx; ++i) {
      const Vec2 q = grid.centre(i, j);
      near.clear();
      world.disc_proximities(q, kProbeRadius, ignore, margin, near);
      const Vec2 to_edge = (q - scene.arena_min).cwiseMin(scene.arena_max - q);
      double c = std::min(to_edge.x(), to_edge.y());
      if (c > margin) c = kInfinity;
      for (const Proximity& proximity : near) c = std::min(c, proximity.distance + kProbeRadius);
      grid.c[static_cast<std::size_t>(j) * grid.nx + i] = c;
    }
  return grid;
}

enum class Extremum { None, Minimum, Maximum };

/// Whether `value(k)` (k cells away from a cell along a line, value(0) the cell's c) has an
/// extremum at k = 0, its flat stretch counted as one extremum (see the header). `max_flat` is
/// the longest flat stretch (metres) whose every cell is a minimum; in a longer one, only the
/// cells within one cell of either end are: the end of a stretch flat to within a tolerance is
/// fuzzy by about a cell, the last cell of a corridor may be a bit higher than the corridor and
/// then sees a stretch ending one cell further. (A cell need not be the lowest of its stretch:
/// what counts is that c leaves the stretch upwards on both sides.)
template <class Value>
Extremum extremum(const Value& value, const ClearanceGrid& grid, double max_flat) {
  const double c = value(0);
  // Flat = close to this cell's c, not to the previous cell's: a slow slope is no flat stretch.
  const auto flat = [&](int k) { return std::abs(value(k) - c) <= grid.flat; };
  // Steps to the first cell off the flat stretch, each way; beyond the grid (c = 0) a stretch of
  // c within the tolerance of 0 would never end.
  const int limit = grid.nx + grid.ny;
  int forward = 1, backward = 1;
  while (forward < limit && flat(forward)) ++forward;
  while (backward < limit && flat(-backward)) ++backward;
  const double ahead = value(forward), behind = value(-backward);
  if (ahead < c && behind < c) return Extremum::Maximum;
  if (!(ahead > c && behind > c)) return Extremum::None;
  const double length = (forward + backward - 1) * grid.cell;
  const bool at_an_end = std::min(forward, backward) <= 2;
  return length <= max_flat || at_an_end ? Extremum::Minimum : Extremum::None;
}

/// Whether cell (i, j) is a saddle with the direction of travel (di, dj): c peaks across it, and
/// along it the ridge height (the highest c of the next row within one cell across) has a
/// minimum at the cell. Along the line itself c can stay flat where the ridge bends away: in a
/// passage between a wall's end and a face parallel to the direction of travel, the points
/// equidistant from both lie on a parabola around the end, so on the straight line through the
/// narrowest point the face's constant distance is the minimum of c on both sides.
bool is_saddle(const ClearanceGrid& grid, int i, int j, int di, int dj, double max_flat) {
  const int ai = dj, aj = di;  // across
  const auto across = [&](int k) { return grid.at(i + k * ai, j + k * aj); };
  if (extremum(across, grid, kInfinity) != Extremum::Maximum) return false;
  const auto ridge = [&](int k) {
    if (k == 0) return grid.at(i, j);
    const int ri = i + k * di, rj = j + k * dj;
    return std::max({grid.at(ri - ai, rj - aj), grid.at(ri, rj), grid.at(ri + ai, rj + aj)});
  };
  return extremum(ridge, grid, max_flat) == Extremum::Minimum;
}

/// The representative of an 8-connected group of saddle cells: the cell of least c (within the
/// flatness tolerance) nearest to the group's centroid, its direction of travel from `saddle`.
Bottleneck representative(const ClearanceGrid& grid, std::vector<int> group,
                          const std::vector<char>& saddle) {
  std::sort(group.begin(), group.end());  // the tie-break below then does not depend on the fill
  Vec2 centroid = Vec2::Zero();
  double least = kInfinity;
  for (int k : group) {
    centroid += grid.centre(k);
    least = std::min(least, grid.c[k]);
  }
  centroid /= static_cast<double>(group.size());
  int best = group.front();
  double best_offset = kInfinity;
  for (int k : group) {
    const double offset = (grid.centre(k) - centroid).norm();
    if (grid.c[k] <= least + grid.flat && offset < best_offset) best = k, best_offset = offset;
  }
  const Vec2 through = saddle[best] == 1 ? Vec2::UnitX() : Vec2::UnitY();
  return Bottleneck{grid.centre(best), grid.c[best], through};
}

}  // namespace

std::vector<Bottleneck> find_bottlenecks(const World& world, BodyMask ignore,
                                         const BottleneckParameters& parameters) {
  if (!(parameters.cell > 0))
    throw std::invalid_argument("find_bottlenecks: cell must be positive");
  if (!(parameters.max_clearance > 0))
    throw std::invalid_argument("find_bottlenecks: max_clearance must be positive");
  if (!(parameters.flat_tolerance_in_cells >= 0 && parameters.flat_tolerance_in_cells < 1))
    throw std::invalid_argument("find_bottlenecks: flat_tolerance_in_cells must be in [0, 1)");
  const ClearanceGrid grid = clearance_grid(world, ignore, parameters);
  const int nx = grid.nx, ny = grid.ny;

  // The saddle cells, each with its direction of travel (0 = none, 1 = +x, 2 = +y).
  std::vector<char> saddle(grid.c.size(), 0);
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const double c = grid.at(i, j);
      if (!(c > 0) || c < parameters.min_clearance || c > parameters.max_clearance) continue;
      const double max_flat = parameters.max_flat_length_in_widths * 2.0 * c;
      char& s = saddle[static_cast<std::size_t>(j) * nx + i];
      if (is_saddle(grid, i, j, 1, 0, max_flat)) s = 1;
      else if (is_saddle(grid, i, j, 0, 1, max_flat)) s = 2;
    }

  // One candidate per 8-connected group: a passage a few cells wide or long is one passage.
  std::vector<Bottleneck> candidates;
  std::vector<char> seen(saddle.size(), 0);
  std::vector<int> group, stack;
  for (int start = 0; start < static_cast<int>(saddle.size()); ++start) {
    if (!saddle[start] || seen[start]) continue;
    group.clear();
    seen[start] = 1;
    stack.push_back(start);
    while (!stack.empty()) {
      const int k = stack.back();
      stack.pop_back();
      group.push_back(k);
      const int i = k % nx, j = k / nx;
      for (int dj = -1; dj <= 1; ++dj)
        for (int di = -1; di <= 1; ++di) {
          const int ni = i + di, nj = j + dj;
          if (ni < 0 || ni >= nx || nj < 0 || nj >= ny) continue;
          const int n = nj * nx + ni;
          if (saddle[n] && !seen[n]) {
            seen[n] = 1;
            stack.push_back(n);
          }
        }
    }
    candidates.push_back(representative(grid, group, saddle));
  }
  std::sort(candidates.begin(), candidates.end(), [](const Bottleneck& a, const Bottleneck& b) {
    return std::make_tuple(a.clearance, a.position.x(), a.position.y()) <
           std::make_tuple(b.clearance, b.position.x(), b.position.y());
  });

  // A candidate within the clearance of a narrower one kept before lies in the same passage (two
  // passages apart have an obstacle between them, farther from either saddle than its own
  // clearance): the grid's aliasing of a ridge that runs obliquely to the axes, or a bump of the
  // ridge within a passage, split it into several groups.
  std::vector<Bottleneck> bottlenecks;
  for (const Bottleneck& candidate : candidates) {
    const bool same_passage = std::any_of(
        bottlenecks.begin(), bottlenecks.end(), [&](const Bottleneck& kept) {
          return (candidate.position - kept.position).norm() < candidate.clearance;
        });
    if (!same_passage) bottlenecks.push_back(candidate);
  }
  return bottlenecks;
}

}  // namespace segman
