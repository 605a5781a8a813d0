// A resolution-complete fallback for the Bi-RRT: A* over a square lattice of the same free space,
// with the Bi-RRT's own validity rule (bi_rrt.hpp: interior states grown by motion_resolution / 2,
// at most RrtParameters::check_step() apart; start and goal with the true shape at
// endpoint_tolerance).
//
// Why: RRTConnect is probabilistically complete, but where the free band of a passage is a few
// centimetres wide and metres long (a 0.27 m agent in a 0.3 m corridor, an inflated object
// footprint in it) its sample cap ends every try before a tree threads the passage. The lattice
// finds such a path whenever the band holds a row of lattice points (lattice_cell smaller than
// the band), and proves its absence at that resolution by exhausting the reachable points. It is
// the Bi-RRT's caller's fallback, never its replacement: plan_path runs it only after every
// Bi-RRT try failed (RrtParameters::lattice_fallback).
#pragma once

#include "motion/free_space.hpp"
#include "motion/rrt_parameters.hpp"
#include "scene/scene.hpp"

#include <vector>

namespace segman {

struct LatticePath {
  bool found = false;
  std::vector<Vec2> waypoints;  ///< start ... goal, shortcut, at most `range` apart
  long expanded = 0;            ///< lattice points expanded
  bool exhausted = false;       ///< not found because every reachable point was expanded
};

/// The outcome of a path disproof (lattice_disproves_path).
struct PathDisproof {
  bool disproved = false;  ///< no path of the validity rule exists
  long checked = 0;        ///< lattice points tested
};

/// A cheap proof that no path from `start` to `goal` exists under the validity rule of the
/// Bi-RRT and of plan_lattice_path (every point of their paths penetrates by at most
/// parameters.endpoint_tolerance). A lattice of spacing <= parameters.disproof_cell spanning the
/// space's bounds, 8-connected; a lattice point is open when FreeSpace::may_be_free_within says a
/// position within half a cell diagonal of it may be free. Along any valid path the nearest
/// lattice point moves to an 8-neighbour at a time and always is open, so when the start's
/// nearest point cannot reach the goal's, there is no path. `start` and `goal` must be valid
/// (plan_path checks them first). Never disproved when the search is
/// stopped (parameters.stop) or a point count exceeds parameters.lattice_max_points.
PathDisproof lattice_disproves_path(const FreeSpace& space, const Vec2& start, const Vec2& goal,
                                    const RrtParameters& parameters);

/// A path from `start` to `goal` (both already checked valid by the caller) on the lattice of
/// spacing parameters.lattice_cell over the space's bounds, 8-connected, at most
/// parameters.lattice_max_points expansions. The lattice path is shortcut greedily (a straight
/// piece replaces a run of lattice edges wherever the validity rule holds along it) and densified
/// to parameters.range, like a Bi-RRT path.
LatticePath plan_lattice_path(const FreeSpace& space, const Vec2& start, const Vec2& goal,
                              const RrtParameters& parameters);

}  // namespace segman
