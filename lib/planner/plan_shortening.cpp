#include "planner/plan_shortening.hpp"

#include "manipulation_plan/clearance.hpp"
#include "manipulation_plan/polyline.hpp"
#include "manipulation_plan/validator.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>
#include <optional>

namespace segman {
namespace {
/// How far below what it must keep a shortened path's exact clearance may be, metres. An
/// endpoint inside a polygon's corner (within the sagitta, outside the grown box) leaves it
/// straight out, which can bring it a hair closer to a body it touches there (0.3 um measured at
/// a grasp on PCG 1, seed 6). 1 um: the validator's own resolution (0.5 um).
constexpr double kClearanceRounding = 1e-6;

/// Whether the straight edge a-b keeps, from every obstacle, what it must (exactly, to rounding).
bool edge_keeps(const Vec2& a, const Vec2& b, const std::vector<SegmentObstacle>& obstacles,
                const std::vector<double>& kept) {
  for (std::size_t i = 0; i < obstacles.size(); ++i)
    if (path_clearance({a, b}, obstacles[i].obstacle, kept[i]) < kept[i] - kClearanceRounding) return false;
  return true;
}

/// The planner's `path` pulled taut (PlanShorteningParameters::taut_step_m, taut_rounds,
/// taut_passes): densified, shortcut greedily (from each kept point one straight edge to the
/// following points for as long as each keeps every clearance), then each bend moved towards the
/// chord of its neighbours as far as both its edges keep every clearance (a bisection per bend
/// and round); again from the result in the next pass. Every edge of the result keeps what each
/// obstacle must, so it is a candidate like a searched path.
std::vector<Vec2> taut_path(const std::vector<Vec2>& path, const std::vector<SegmentObstacle>& obstacles,
                            const std::vector<double>& kept, const PlanShorteningParameters& parameters) {
  const auto keeps = [&](const Vec2& a, const Vec2& b) { return edge_keeps(a, b, obstacles, kept); };
  std::vector<Vec2> taut = path;
  // Each pass shortcuts, then moves the bends; the moved bends open shortcuts for the next pass.
  for (int pass = 0; pass < parameters.taut_passes; ++pass) {
    const std::vector<Vec2> dense = densify(taut, parameters.taut_step_m);
    taut = {dense.front()};
    for (std::size_t i = 0; i + 1 < dense.size();) {
      std::size_t j = i + 1;
      while (j + 1 < dense.size() && keeps(dense[i], dense[j + 1])) ++j;
      taut.push_back(dense[j]);
      i = j;
    }
    for (int round = 0; round < parameters.taut_rounds; ++round) {
      bool moved = false;
      for (std::size_t k = 1; k + 1 < taut.size(); ++k) {
        const Vec2 before = taut[k - 1], after = taut[k + 1];
        // The bend's target: its projection on the chord of its neighbours.
        const Vec2 chord = after - before;
        const double t = chord.squaredNorm() > 0
                             ? std::clamp((taut[k] - before).dot(chord) / chord.squaredNorm(), 0.0, 1.0)
                             : 0.0;
        const Vec2 target = before + t * chord;
        const auto fits = [&](double f) {
          const Vec2 q = taut[k] + f * (target - taut[k]);
          return keeps(before, q) && keeps(q, after);
        };
        double lo = 0.0, hi = 1.0;  // the fraction of the way to the target that fits, at least
        if (fits(1.0)) {
          lo = 1.0;
        } else {
          for (int step = 0; step < 12; ++step) (fits((lo + hi) / 2) ? lo : hi) = (lo + hi) / 2;
        }
        if (lo > 0.0 && lo * (target - taut[k]).norm() > 1e-6) {
          taut[k] += lo * (target - taut[k]);
          moved = true;
        }
      }
      // Bends pulled onto their chord are dropped.
      std::vector<Vec2> bends{taut.front()};
      for (std::size_t k = 1; k + 1 < taut.size(); ++k) {
        const Vec2 u = taut[k] - bends.back(), v = taut[k + 1] - taut[k];
        if (std::abs(u.x() * v.y() - u.y() * v.x()) > 1e-12 || u.dot(v) < 0) bends.push_back(taut[k]);
      }
      bends.push_back(taut.back());
      taut = std::move(bends);
      if (!moved) break;
    }
  }
  return taut;
}
}  // namespace

ShorteningCounts shorten_plan(const Scene& scene, Plan& plan, const PlanShorteningParameters& parameters,
                              const Deadline& deadline) {
  ShorteningCounts counts;
  const std::vector<Configuration> along = configurations_along(scene, plan);
  for (std::size_t k = 0; k < plan.segments.size(); ++k) {
    Segment& segment = plan.segments[k];
    const double length = path_length(segment.agent_path);
    counts.before_m += length;
    counts.after_m += length;
    if (segment.agent_path.size() < 3 || deadline.expired()) continue;
    ++counts.segments;
    // What each obstacle must keep: the margin, or the planner's own clearance where smaller.
    const std::vector<SegmentObstacle> obstacles = segment_obstacles(scene, along[k], segment);
    const std::vector<double> kept = obstacle_clearances(obstacles, segment.agent_path, parameters.clearance_m);
    SegmentSpace space = segment_space(scene, along[k], segment);
    std::vector<RoundedBox> grown;
    grown.reserve(space.obstacles.size());
    for (std::size_t i = 0; i < space.obstacles.size(); ++i)
      if (const auto box = grown_box(space.obstacles[i], kept[i])) grown.push_back(*box);
    space.obstacles = std::move(grown);
    // Only what a path no longer than the segment's own can reach matters. The enclosing
    // polygons stick out of the grown corners by up to their sagitta, which can close a gap the
    // planner's path squeezed through between two corners: then once more with the finer one.
    std::optional<PolygonPath> taken;
    bool found_shorter = false, was_too_close = false;
    for (const double sag : {parameters.search.sag, parameters.fine_sag_m}) {
      ShortestPathParameters search = parameters.search;
      search.sag = sag;
      const PolygonPath shortest =
          shortest_path_in(space, segment.agent_path.front(), segment.agent_path.back(), search, length + 1e-6);
      if (!shortest.found || shortest.length > length - parameters.min_gain_m) {
        spdlog::debug("shortening: segment {} ({:.3f} m, {} points), sagitta {} m: {}", k, length,
                      segment.agent_path.size(), sag,
                      shortest.found ? fmt::format("the shortest path is {:.3f} m", shortest.length)
                                     : std::string("no path found"));
        continue;
      }
      found_shorter = true;
      // The polygons keep every clearance up to rounding; the exact check says so or refuses.
      const std::vector<double> reached = obstacle_clearances(obstacles, shortest.points, parameters.clearance_m);
      std::size_t short_of = 0;
      while (short_of < kept.size() && reached[short_of] >= kept[short_of] - kClearanceRounding) ++short_of;
      if (short_of < kept.size()) {
        was_too_close = true;
        spdlog::debug("shortening: segment {}, sagitta {} m: the shortest path comes {:.3e} m from {} {} "
                      "(moving part {}), which it must keep {:.3e} m from",
                      k, sag, reached[short_of], obstacles[short_of].wall ? "wall" : "body",
                      obstacles[short_of].index, obstacles[short_of].moving_part, kept[short_of]);
        continue;
      }
      Segment shorter = segment;
      shorter.agent_path = shortest.points;
      if (const ValidationResult check = validate_continuation(scene, along[k], {shorter}); !check.valid) {
        spdlog::debug("shortening: segment {} keeps its path ({:.3f} m, shortest {:.3f} m): {}", k,
                      length, shortest.length, check.summary);
        break;
      }
      taken = shortest;
      break;
    }
    // No path found by either search: the planner's own path pulled taut, checked the same way.
    if (!taken && !found_shorter && !deadline.expired()) {
      PolygonPath pulled;
      pulled.points = taut_path(segment.agent_path, obstacles, kept, parameters);
      pulled.length = path_length(pulled.points);
      pulled.found = true;
      Segment shorter = segment;
      shorter.agent_path = pulled.points;
      if (pulled.length <= length - parameters.min_gain_m) {
        found_shorter = true;
        const ValidationResult check = validate_continuation(scene, along[k], {shorter});
        spdlog::debug("shortening: segment {} ({:.3f} m) pulled taut to {:.3f} m{}", k, length,
                      pulled.length, check.valid ? "" : ": " + check.summary);
        if (check.valid) taken = pulled;
      }
    }
    counts.shorter += found_shorter ? 1 : 0;
    counts.too_close += was_too_close && !taken ? 1 : 0;
    if (!taken) continue;
    Segment shorter = segment;
    shorter.agent_path = taken->points;
    const PolygonPath& shortest = *taken;
    ++counts.accepted;
    counts.after_m += shortest.length - length;
    segment = std::move(shorter);
  }
  spdlog::debug("shortening: {} of {} segments shortened ({} had a shorter path), agent path "
                "{:.3f} -> {:.3f} m",
                counts.accepted, counts.segments, counts.shorter, counts.before_m, counts.after_m);
  return counts;
}

}  // namespace segman
