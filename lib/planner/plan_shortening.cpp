#include "planner/plan_shortening.hpp"

#include "manipulation_plan/polyline.hpp"
#include "manipulation_plan/validator.hpp"

#include <spdlog/spdlog.h>

namespace segman {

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
    // Only what a path no longer than the segment's own can reach matters.
    const PolygonPath shortest =
        shortest_path_in(segment_space(scene, along[k], segment), segment.agent_path.front(),
                         segment.agent_path.back(), parameters.search, length + 1e-6);
    if (!shortest.found || shortest.length > length - parameters.min_gain_m) {
      spdlog::debug("shortening: segment {} ({:.3f} m, {} points): {}", k, length,
                    segment.agent_path.size(),
                    shortest.found ? fmt::format("the shortest path is {:.3f} m", shortest.length)
                                   : std::string("no path found"));
      continue;
    }
    ++counts.shorter;
    Segment shorter = segment;
    shorter.agent_path = shortest.points;
    if (const ValidationResult check = validate_continuation(scene, along[k], {shorter}); !check.valid) {
      spdlog::debug("shortening: segment {} keeps its path ({:.3f} m, shortest {:.3f} m): {}", k,
                    length, shortest.length, check.summary);
      continue;
    }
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
