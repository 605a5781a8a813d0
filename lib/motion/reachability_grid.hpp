// A coarse answer to "can the agent get from a to b?" before a Bi-RRT query is paid for: the
// agent's free space sampled on a grid and split into 4-connected components. A query whose
// endpoints lie in different components almost surely has no path (only a passage narrower than
// a cell could join them), so a planner skips the Bi-RRT there, which otherwise spends its whole
// sample budget (tens of milliseconds) proving nothing. When the grid says "maybe", the Bi-RRT
// decides: the grid never makes a path, it only saves hopeless searches.
#pragma once

#include "world/world.hpp"

#include <cstdint>
#include <optional>
#include <vector>

namespace segman {

/// Which cells of a ReachabilityGrid the agent disc fits in as far as the walls are concerned.
/// Walls never move, so a planner that rebuilds its grid after every change of the bodies keeps
/// one of these and pays only for the cells near the bodies (~40 000 disc checks at 2 cm cells
/// in a 4 m arena, against a few hundred).
class AgentWallRaster {
 public:
  AgentWallRaster(const World& world, double cell);

 private:
  friend class ReachabilityGrid;
  double cell_;
  int nx_ = 0, ny_ = 0;
  std::vector<char> free_;  ///< per cell: the disc at its centre penetrates no wall
};

class ReachabilityGrid {
 public:
  /// Samples the agent disc (scene agent radius) against the World as it is now, `passable`
  /// bodies ignored, at the centres of square cells of side `cell` over the arena.
  ReachabilityGrid(const World& world, BodyMask passable, double cell);
  /// The same grid, with the walls' part taken from `walls` (made for this World): only the cells
  /// the disc could reach a non-passable body from are checked again.
  ReachabilityGrid(const World& world, BodyMask passable, const AgentWallRaster& walls);
  /// The components of a raster made elsewhere: `free` holds nx x ny cells of side `cell`, row
  /// by row from `origin` (the arena's lower corner).
  ReachabilityGrid(const Vec2& origin, double cell, int nx, int ny, const std::vector<char>& free);

  /// False when every free cell around `a` (its own and the 8 neighbouring ones) is in another
  /// component than every free cell around `b`; true otherwise, including when either point has
  /// no free cell around it (the grid cannot tell).
  bool may_connect(const Vec2& a, const Vec2& b) const;

  /// Number of 4-connected components of free cells.
  int components() const { return components_; }
  /// Number of free cells (the agent disc at the centre collides with nothing).
  long free_cells() const;

 private:
  /// Labels the 4-connected components of the `free` cells.
  void label(const std::vector<char>& free);
  friend class BodyPlaceReachability;
  std::vector<int> labels_near(const Vec2& p) const;

  Vec2 origin_;
  double cell_;
  int nx_ = 0, ny_ = 0;
  std::vector<std::int32_t> label_;  ///< per cell: -1 blocked, else its component
  int components_ = 0;
};

/// Where the agent can go with one body put anywhere, the others where the World has them: the
/// agent's free cells without that body, made once, and the body's footprint (the cells where the
/// agent disc would penetrate it) as a stencil of cells, shifted to each place. A search over the
/// body's places (a regrasp-aware object route) asks it at every place it considers a regrasp at;
/// a place costs one flood fill, not a new raster. The stencil is shifted by whole cells: a place
/// is rounded to the nearest cell offset from the body's current position, so places on a lattice
/// of the cell's pitch from there are exact.
class BodyPlaceReachability {
 public:
  /// The bodies of `passable` are left out as the ReachabilityGrid's are.
  BodyPlaceReachability(const World& world, int body, double cell, BodyMask passable = 0);
  /// The agent's components with the body at `place`.
  ReachabilityGrid with_body_at(const Vec2& place) const;
  /// Which of `points` (at most 32) the agent can get between with the body at `place`, as
  /// ReachabilityGrid::may_connect of with_body_at(place) says: per point, a bit mask of the
  /// others. Mostly without the whole flood: points joined within a window around the body are
  /// joined, points in different components without the body are not; only the rest (a body
  /// that may cut a corridor) pays for the flood of the whole arena.
  std::vector<std::uint32_t> links_with_body_at(const Vec2& place,
                                                const std::vector<Vec2>& points) const;
  double cell() const { return cell_; }

 private:
  /// The cell of the body's origin when the body is put at `place` (the shift rounded to cells).
  std::pair<int, int> body_cell(const Vec2& place) const;

  Vec2 origin_;
  double cell_;
  int nx_ = 0, ny_ = 0;
  Vec2 body_start_;
  std::vector<char> free_;  ///< the agent disc at the cell's centre penetrates nothing but the body
  std::vector<std::pair<int, int>> stencil_;  ///< cell offsets (from the body's cell) it blocks
  int reach_ = 0;  ///< the window's margin beyond the stencil, cells (two agent diameters)
  std::optional<ReachabilityGrid> without_body_;  ///< the components of free_
};

/// The ReachabilityGrid of the World's current body positions, kept while no body moves and
/// rebuilt from one AgentWallRaster (made on first use) when one has.
class CachedReachability {
 public:
  /// Grids of `cell`, no body passable.
  explicit CachedReachability(double cell) : cell_(cell) {}
  const ReachabilityGrid& grid(const World& world);
  /// A grid with the bodies of `passable` ignored, built now from the same wall raster.
  ReachabilityGrid grid_without(const World& world, BodyMask passable);

 private:
  const AgentWallRaster& walls(const World& world);
  double cell_;
  std::optional<AgentWallRaster> walls_;
  std::optional<ReachabilityGrid> grid_;
  std::vector<Vec2> bodies_;  ///< the body positions grid_ was built for
};

}  // namespace segman
