// Local occupancy grids (LOG, paper IV-B.3, Fig. 5; docs/design.md): the picture of the
// neighbourhood of an obstacle that scores configurations (S_x) and proposes subgoals.
//
// The reference renders the LOG with a 30 x 30 px top-down camera and counts coloured pixels.
// Here the three regions are exact polygon sets (CGAL Polygon_set_2 over the
// Exact_predicates_exact_constructions_kernel), so their areas carry no pixel error:
//   window : a square of side Phase2Parameters::log_window_side() (3.1 m) around a point,
//            intersected with the floor;
//   red    : footprints of the walls and the bodies in the current configuration, within the
//            window ("objects");
//   blue   : the initial footprints of the objects of o_set, the agent's initial disc and the
//            discs of agent radius along the path found with o_set removed ("what a good
//            configuration keeps clear"), within the window, minus red;
//   green  : window - red - blue ("free space").
// The blue sources depend only on the tree (o_set), not on the node, so their union is built
// once per tree (LogBlueRegion) and, for the fixed scoring window around an object's initial
// position, clipped once (LogBlueRegion::clipped_to) and then shared, not copied. A scoring LOG
// then costs the union of the node's red footprints and one difference (about 1 ms on Four
// Blocks, tests/microbenchmarks/log_areas.cpp).
//
// Not thread-safe: CGAL's lazy exact numbers are shared between copies.
#pragma once

#include "planner/phase2/log_shapes.hpp"
#include "planner/phase2/phase2_parameters.hpp"
#include "scene/scene.hpp"
#include "world/world.hpp"

#include <memory>
#include <optional>
#include <random>
#include <vector>

namespace segman {

/// The axis-aligned rectangle a LOG covers.
struct LogWindow {
  Vec2 min = Vec2::Zero();
  Vec2 max = Vec2::Zero();

  /// The square of side `side` centred on `centre`, intersected with the floor
  /// [floor_min, floor_max] (Scene::arena_min / arena_max). Empty if they do not overlap.
  static LogWindow around(const Vec2& centre, double side, const Vec2& floor_min,
                          const Vec2& floor_max);
  bool empty() const { return !(max.x() > min.x() && max.y() > min.y()); }
  double area() const { return empty() ? 0.0 : (max - min).prod(); }
  bool contains(const Vec2& p) const;
  bool operator==(const LogWindow& other) const { return min == other.min && max == other.max; }
};

/// What a tree's LOGs paint blue (paper IV-B.3: "the path taken by the agent if o_set were
/// removed, the initial position of each o, and the agent's initial position").
struct LogBlueSources {
  /// Footprints of the objects of o_set in the configuration Phase II started from.
  std::vector<RoundedBox> initial_footprints;
  /// The agent's initial position: a disc of Phase2Parameters::start_disc_radius (0.3 m).
  /// *ref* paints that disc at the first point of the removal path, which is the agent's start
  /// for type 0 (agent -> goal object) and the goal object's start for type 1; set it to
  /// removal_path.front() to reproduce the reference in both cases.
  Vec2 agent_start = Vec2::Zero();
  /// The path found with o_set removed (preliminary elimination): a disc of path_disc_radius
  /// at each point.
  std::vector<Vec2> removal_path;
  /// The agent's radius (*ref* paints 0.2 m, the agent radius of most tasks).
  double path_disc_radius = 0.2;
};

/// The union of a tree's blue sources, built once per tree (see file comment).
class LogBlueRegion {
 public:
  LogBlueRegion(const LogBlueSources& sources, const Phase2Parameters& params);

  /// This region intersected with `window`; a LocalOccupancyGrid over the same window then
  /// skips that intersection (use it for the scoring windows, which never move in a tree).
  LogBlueRegion clipped_to(const LogWindow& window) const;
  /// The window this region was clipped to, if any.
  const std::optional<LogWindow>& clip_window() const;
  double area() const;
  /// The region as polygons with holes.
  std::vector<PolygonWithHoles2> polygons() const;

 private:
  struct Impl;
  explicit LogBlueRegion(std::shared_ptr<const Impl> impl);
  std::shared_ptr<const Impl> impl_;
  friend class LocalOccupancyGrid;
};

enum class LogColour { Red, Blue, Green };

/// One LOG: a window, its red / blue / green regions and their areas.
class LocalOccupancyGrid {
 public:
  /// `occupied`: the red sources, e.g. occupied_footprints(scene, x). Footprints outside the
  /// window cost nothing.
  LocalOccupancyGrid(const LogWindow& window, const std::vector<RoundedBox>& occupied,
                     const LogBlueRegion& blue, const Phase2Parameters& params);

  const LogWindow& window() const;
  double area(LogColour colour) const;
  /// Configuration score of this window (paper IV-B.3, *ref* scene_score):
  ///   S_x = w * area(green) + blue_weight_factor * w * area(blue),  w = 0.0022 / 0.0107 m^-2.
  double configuration_score() const;
  /// The region of `colour` as polygons with holes (computed on request).
  std::vector<PolygonWithHoles2> polygons(LogColour colour) const;

  /// True when p lies in the interior of the green region (in the window, in neither red nor
  /// the blue sources).
  bool in_green(const Vec2& p) const;
  /// Up to `count` subgoal candidates (paper IV-B.5: "the green areas in the LOG are proposed as
  /// candidate subgoal locations"), independent and uniform over the green area: points are drawn
  /// uniformly in the window and kept when in_green (rejection sampling: exactly uniform on the
  /// green set, and green is most of the window in practice, so few draws are wasted; no
  /// triangulation needed). Stops after candidate_attempts_per_sample * count draws, so a
  /// vanishing green region returns fewer points. Deterministic for a given rng state on every
  /// platform (the draws use the raw 64-bit outputs, not std::uniform_real_distribution).
  std::vector<Vec2> sample_green(int count, std::mt19937_64& rng) const;

 private:
  struct Impl;
  std::shared_ptr<Impl> impl_;
};

/// The red sources of configuration `x`: every wall and every part of every body at its
/// position in x, except the bodies in `exclude`. (*ref*'s LOG scenes draw the walls and the
/// obstacles but neither the agent nor the goal object: pass body_bit(goal object) to match.)
std::vector<RoundedBox> occupied_footprints(const Scene& scene, const Configuration& x,
                                            BodyMask exclude = 0);

/// The LOG of configuration x in the window of side params.log_window_side() around `centre`.
LocalOccupancyGrid make_local_occupancy_grid(const Scene& scene, const Configuration& x,
                                             const Vec2& centre, const LogBlueRegion& blue,
                                             const Phase2Parameters& params, BodyMask exclude = 0);

/// S_x of a node (paper IV-B.3): the configuration scores of the LOGs around the initial
/// positions of the objects of o_set, summed and divided by |o_set| (= logs.size()).
double object_set_configuration_score(const std::vector<LocalOccupancyGrid>& logs);

/// How many candidates the reference proposes for a green area: one green cell in
/// candidate_keep_every, i.e. round(green_area / log_cell_area / candidate_keep_every).
int reference_candidate_count(double green_area, const Phase2Parameters& params);

}  // namespace segman
