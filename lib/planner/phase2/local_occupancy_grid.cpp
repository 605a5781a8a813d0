#include "planner/phase2/local_occupancy_grid.hpp"

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Polygon_2.h>
#include <CGAL/Polygon_set_2.h>
#include <CGAL/Polygon_with_holes_2.h>

#include <algorithm>
#include <cmath>
#include <iterator>
#include <limits>
#include <stdexcept>

namespace segman {

namespace {

// Exact constructions: the intersection points of overlapping discs and boxes are exact, so
// the areas below are the exact areas of the input polygons (whose vertices are doubles).
using Kernel = CGAL::Exact_predicates_exact_constructions_kernel;
using Point = Kernel::Point_2;
using ExactPolygon = CGAL::Polygon_2<Kernel>;
using ExactPolygonWithHoles = CGAL::Polygon_with_holes_2<Kernel>;
using PolygonSet = CGAL::Polygon_set_2<Kernel>;

ExactPolygon to_exact(const Polygon2& polygon) {
  ExactPolygon exact;
  for (const Vec2& p : polygon) exact.push_back(Point(p.x(), p.y()));
  return exact;
}

ExactPolygon rectangle(const Vec2& min, const Vec2& max) {
  return to_exact({min, Vec2(max.x(), min.y()), max, Vec2(min.x(), max.y())});
}

/// The union of `polygons` (CGAL's divide-and-conquer aggregated join: much faster than
/// joining one polygon at a time).
PolygonSet union_of(const std::vector<ExactPolygon>& polygons) {
  PolygonSet set;
  if (!polygons.empty()) set.join(polygons.begin(), polygons.end());
  return set;
}

double area_of(const PolygonSet& set) {
  std::vector<ExactPolygonWithHoles> regions;
  set.polygons_with_holes(std::back_inserter(regions));
  Kernel::FT total = 0;
  for (const auto& region : regions) {
    total += CGAL::abs(region.outer_boundary().area());
    for (auto hole = region.holes_begin(); hole != region.holes_end(); ++hole)
      total -= CGAL::abs(hole->area());
  }
  return CGAL::to_double(total);
}

Polygon2 to_double(const ExactPolygon& polygon) {
  Polygon2 out;
  out.reserve(polygon.size());
  for (auto v = polygon.vertices_begin(); v != polygon.vertices_end(); ++v)
    out.emplace_back(CGAL::to_double(v->x()), CGAL::to_double(v->y()));
  return out;
}

std::vector<PolygonWithHoles2> to_double(const PolygonSet& set) {
  std::vector<ExactPolygonWithHoles> regions;
  set.polygons_with_holes(std::back_inserter(regions));
  std::vector<PolygonWithHoles2> out;
  out.reserve(regions.size());
  for (const auto& region : regions) {
    PolygonWithHoles2 r;
    r.outer = to_double(region.outer_boundary());
    for (auto hole = region.holes_begin(); hole != region.holes_end(); ++hole)
      r.holes.push_back(to_double(*hole));
    out.push_back(std::move(r));
  }
  return out;
}

/// A uniform double in [0, 1) from the top 53 bits of one draw (the same on every platform).
double unit_draw(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

// The shape's exact extents (shape_bounds: centre -+ half the size for an axis-aligned box).
bool overlaps(const RoundedBox& box, const LogWindow& window) {
  const Bounds b = shape_bounds(box);
  return b.lower.x() < window.max.x() && b.upper.x() > window.min.x() && b.lower.y() < window.max.y() &&
         b.upper.y() > window.min.y();
}

bool inside(const RoundedBox& box, const LogWindow& window) {
  const Bounds b = shape_bounds(box);
  return b.lower.x() >= window.min.x() && b.upper.x() <= window.max.x() && b.lower.y() >= window.min.y() &&
         b.upper.y() <= window.max.y();
}

/// An axis-aligned rectangle, painted as one: a turned box or a polygon never is.
bool is_plain_rectangle(const RoundedBox& box, const Phase2Parameters& params) {
  return is_axis_aligned(box) && (params.corner_segments_per_quarter <= 0 || !(box.corner_radius > 0.0));
}

/// Whether the footprint has an area to paint (a polygon's `size` is unused).
bool has_area(const RoundedBox& box) {
  return box.kind == ShapeKind::Polygon || (box.size.x() > 0.0 && box.size.y() > 0.0);
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// LogWindow

LogWindow LogWindow::around(const Vec2& centre, double side, const Vec2& floor_min,
                            const Vec2& floor_max) {
  const Vec2 half(0.5 * side, 0.5 * side);
  LogWindow window{(centre - half).cwiseMax(floor_min), (centre + half).cwiseMin(floor_max)};
  if (window.empty()) window.max = window.min;  // a canonical empty window
  return window;
}

bool LogWindow::contains(const Vec2& p) const {
  return p.x() >= min.x() && p.x() <= max.x() && p.y() >= min.y() && p.y() <= max.y();
}

// ---------------------------------------------------------------------------------------------
// LogBlueRegion

struct LogBlueRegion::Impl {
  PolygonSet set;
  std::optional<LogWindow> clip_window;
  /// Bounding box of the set's vertices, so that clipping to a window that contains the whole
  /// region (or misses it) costs no Boolean operation.
  LogWindow bounds;

  /// The set of `region` restricted to `window`, sharing the region's set (no copy) when it
  /// already is (clipped to this window, or entirely inside it).
  static std::shared_ptr<const PolygonSet> clip(const std::shared_ptr<const Impl>& region,
                                                const LogWindow& window) {
    const LogWindow& bounds = region->bounds;
    const bool already_clipped = region->clip_window && *region->clip_window == window;
    if (already_clipped || (window.contains(bounds.min) && window.contains(bounds.max)))
      return std::shared_ptr<const PolygonSet>(region, &region->set);  // aliasing: no copy
    auto inside = std::make_shared<PolygonSet>();
    if (!window.empty() && bounds.min.x() < window.max.x() && bounds.max.x() > window.min.x() &&
        bounds.min.y() < window.max.y() && bounds.max.y() > window.min.y())
      inside->intersection(region->set, PolygonSet(rectangle(window.min, window.max)));
    return inside;
  }
};

LogBlueRegion::LogBlueRegion(std::shared_ptr<const Impl> impl) : impl_(std::move(impl)) {}

LogBlueRegion::LogBlueRegion(const LogBlueSources& sources, const Phase2Parameters& params) {
  params.validate();
  std::vector<ExactPolygon> polygons;
  polygons.reserve(sources.initial_footprints.size() + sources.removal_path.size() + 1);
  for (const RoundedBox& box : sources.initial_footprints)
    if (has_area(box))
      polygons.push_back(to_exact(footprint_polygon(box, params.corner_segments_per_quarter)));
  if (params.start_disc_radius > 0.0)
    polygons.push_back(
        to_exact(disc_polygon(sources.agent_start, params.start_disc_radius, params.disc_segments)));
  if (sources.path_disc_radius > 0.0)
    for (const Vec2& p : sources.removal_path)
      polygons.push_back(to_exact(disc_polygon(p, sources.path_disc_radius, params.disc_segments)));
  LogWindow bounds{Vec2::Constant(std::numeric_limits<double>::infinity()),
                   Vec2::Constant(-std::numeric_limits<double>::infinity())};
  for (const ExactPolygon& polygon : polygons) {
    const CGAL::Bbox_2 box = polygon.bbox();
    bounds.min = bounds.min.cwiseMin(Vec2(box.xmin(), box.ymin()));
    bounds.max = bounds.max.cwiseMax(Vec2(box.xmax(), box.ymax()));
  }
  impl_ = std::make_shared<const Impl>(Impl{union_of(polygons), std::nullopt, bounds});
}

LogBlueRegion LogBlueRegion::clipped_to(const LogWindow& window) const {
  auto clipped = std::make_shared<Impl>(Impl{*Impl::clip(impl_, window), window, impl_->bounds});
  clipped->bounds.min = clipped->bounds.min.cwiseMax(window.min);
  clipped->bounds.max = clipped->bounds.max.cwiseMin(window.max);
  return LogBlueRegion(std::move(clipped));
}

const std::optional<LogWindow>& LogBlueRegion::clip_window() const { return impl_->clip_window; }

double LogBlueRegion::area() const { return area_of(impl_->set); }

std::vector<PolygonWithHoles2> LogBlueRegion::polygons() const { return to_double(impl_->set); }

// ---------------------------------------------------------------------------------------------
// LocalOccupancyGrid

struct LocalOccupancyGrid::Impl {
  LogWindow window;
  PolygonSet red;          ///< occupied, within the window
  /// The tree's blue region within the window (before "minus red"), often shared with it.
  std::shared_ptr<const PolygonSet> blue_source;
  PolygonSet blue;         ///< blue_source - red
  std::optional<PolygonSet> green;  ///< window - red - blue, built on request (plots only)
  double red_area = 0.0, blue_area = 0.0, green_area = 0.0;
  double green_weight = 0.0, blue_weight = 0.0;  ///< score per m^2
  int attempts_per_sample = 1;  ///< Phase2Parameters::candidate_attempts_per_sample

  const PolygonSet& green_set() {
    if (!green) {
      green.emplace();
      if (!window.empty()) {
        green->insert(rectangle(window.min, window.max));
        green->difference(red);
        green->difference(blue);
      }
    }
    return *green;
  }
};

LocalOccupancyGrid::LocalOccupancyGrid(const LogWindow& window,
                                       const std::vector<RoundedBox>& occupied,
                                       const LogBlueRegion& blue, const Phase2Parameters& params)
    : impl_(std::make_shared<Impl>()) {
  params.validate();
  Impl& log = *impl_;
  log.window = window;
  log.green_weight = params.green_score_per_m2();
  log.blue_weight = params.blue_weight_factor * log.green_weight;
  log.attempts_per_sample = params.candidate_attempts_per_sample;
  if (window.empty()) return;

  // Red: plain rectangles are clipped to the window here (a rectangle stays a rectangle); only
  // polygons crossing the window boundary need a Boolean intersection afterwards.
  std::vector<ExactPolygon> red_polygons;
  bool crosses_window = false;
  for (const RoundedBox& box : occupied) {
    if (!has_area(box) || !overlaps(box, window)) continue;
    if (is_plain_rectangle(box, params)) {
      const Vec2 half = 0.5 * box.size;
      red_polygons.push_back(rectangle((box.center - half).cwiseMax(window.min),
                                       (box.center + half).cwiseMin(window.max)));
    } else {
      crosses_window = crosses_window || !inside(box, window);
      red_polygons.push_back(to_exact(footprint_polygon(box, params.corner_segments_per_quarter)));
    }
  }
  log.red = union_of(red_polygons);
  if (crosses_window) log.red.intersection(rectangle(window.min, window.max));

  // Blue: the tree's sources within the window, minus red.
  log.blue_source = LogBlueRegion::Impl::clip(blue.impl_, window);
  log.blue.difference(*log.blue_source, log.red);

  // Green is the rest of the window: red and blue are disjoint subsets of it, so its area
  // needs no third Boolean operation.
  log.red_area = area_of(log.red);
  log.blue_area = area_of(log.blue);
  log.green_area = std::max(0.0, window.area() - log.red_area - log.blue_area);
}

const LogWindow& LocalOccupancyGrid::window() const { return impl_->window; }

double LocalOccupancyGrid::area(LogColour colour) const {
  switch (colour) {
    case LogColour::Red:
      return impl_->red_area;
    case LogColour::Blue:
      return impl_->blue_area;
    case LogColour::Green:
      break;
  }
  return impl_->green_area;
}

double LocalOccupancyGrid::configuration_score() const {
  return impl_->green_weight * impl_->green_area + impl_->blue_weight * impl_->blue_area;
}

std::vector<PolygonWithHoles2> LocalOccupancyGrid::polygons(LogColour colour) const {
  switch (colour) {
    case LogColour::Red:
      return to_double(impl_->red);
    case LogColour::Blue:
      return to_double(impl_->blue);
    case LogColour::Green:
      break;
  }
  return to_double(impl_->green_set());
}

bool LocalOccupancyGrid::in_green(const Vec2& p) const {
  const Impl& log = *impl_;
  const LogWindow& w = log.window;
  if (!(p.x() > w.min.x() && p.x() < w.max.x() && p.y() > w.min.y() && p.y() < w.max.y()))
    return false;
  // Not in red and not in the blue sources, boundaries included (closed sets).
  return log.red.oriented_side(Point(p.x(), p.y())) == CGAL::ON_NEGATIVE_SIDE &&
         log.blue_source->oriented_side(Point(p.x(), p.y())) == CGAL::ON_NEGATIVE_SIDE;
}

std::vector<Vec2> LocalOccupancyGrid::sample_green(int count, std::mt19937_64& rng) const {
  std::vector<Vec2> samples;
  const LogWindow& w = impl_->window;
  if (count <= 0 || w.empty() || !(impl_->green_area > 0.0)) return samples;
  samples.reserve(count);
  const Vec2 extent = w.max - w.min;
  const long long max_draws = static_cast<long long>(count) * impl_->attempts_per_sample;
  for (long long draw = 0; draw < max_draws && static_cast<int>(samples.size()) < count; ++draw) {
    const double u = unit_draw(rng);
    const double v = unit_draw(rng);
    const Vec2 p(w.min.x() + u * extent.x(), w.min.y() + v * extent.y());
    if (in_green(p)) samples.push_back(p);
  }
  return samples;
}

// ---------------------------------------------------------------------------------------------
// Free functions

std::vector<RoundedBox> occupied_footprints(const Scene& scene, const Configuration& x,
                                            BodyMask exclude) {
  if (x.bodies.size() != scene.bodies.size())
    throw std::invalid_argument("occupied_footprints: configuration does not match the scene");
  std::vector<RoundedBox> footprints;
  footprints.reserve(scene.walls.size() + scene.bodies.size());
  for (const NamedBox& wall : scene.walls) footprints.push_back(wall.box);
  for (std::size_t b = 0; b < scene.bodies.size(); ++b) {
    if (b < 64 && (exclude & body_bit(static_cast<int>(b)))) continue;
    for (const NamedBox& part : scene.bodies[b].parts) footprints.push_back(part_at(part, x.bodies[b]));
  }
  return footprints;
}

LocalOccupancyGrid make_local_occupancy_grid(const Scene& scene, const Configuration& x,
                                             const Vec2& centre, const LogBlueRegion& blue,
                                             const Phase2Parameters& params, BodyMask exclude) {
  return LocalOccupancyGrid(
      LogWindow::around(centre, params.log_window_side(), scene.arena_min, scene.arena_max),
      occupied_footprints(scene, x, exclude), blue, params);
}

double object_set_configuration_score(const std::vector<LocalOccupancyGrid>& logs) {
  if (logs.empty()) throw std::invalid_argument("object_set_configuration_score: empty o_set");
  double sum = 0.0;
  for (const LocalOccupancyGrid& log : logs) sum += log.configuration_score();
  return sum / static_cast<double>(logs.size());
}

int reference_candidate_count(double green_area, const Phase2Parameters& params) {
  if (!(green_area > 0.0)) return 0;
  return static_cast<int>(
      std::lround(green_area / params.log_cell_area / params.candidate_keep_every));
}

}  // namespace segman
