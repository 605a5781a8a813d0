#include "optimization/path_smoothing.hpp"

#include "optimization/dense_refinement.hpp"
#include "optimization/k_order_program.hpp"
#include "manipulation_plan/polyline.hpp"

#include <algorithm>
#include <cmath>

namespace segman {

namespace {

/// Optimizes one window (its first and last points fixed); true when it is collision-free.
bool smooth_window(const World& world, std::vector<Vec2>& window, const MovingShape& shape,
                   const KomoParameters& params) {
  const int steps = static_cast<int>(window.size()) - 1;
  KOrderProgram program(world, params, steps);
  program.fix_end();
  const int id = program.add_shape(shape);
  program.add_step_and_midpoint_checkpoints(1, steps - 1, id);
  program.add_checkpoint(steps - 1, 0.5, id);
  program.prune_checkpoints(window, params.checkpoint_activation);
  const std::vector<TrajectoryMotion> motions = {{0, steps, id, -1, -1, -1}};
  return optimize_with_refinement(program, window, motions, world, params).collision_free;
}

/// One pass over `path` resampled at smoothing_step, window by window, the window boundaries
/// shifted by `shift` (0..1) of a window so that a second pass smooths across the first one's.
std::vector<Vec2> smoothing_pass(const World& world, const std::vector<Vec2>& path,
                                 const MovingShape& shape, const KomoParameters& params,
                                 double shift, SmoothingResult& result) {
  const ArcLengthPolyline input(path);
  const int steps = std::max(params.smoothing_min_steps,
                             static_cast<int>(std::ceil(input.length() / params.smoothing_step)));
  const std::vector<Vec2> samples = resample_polyline(path, steps);
  // Windows of equal size (at most smoothing_window_steps steps), their boundaries shifted by
  // `shift` of a window: the first and last windows of a shifted pass are the shorter ones.
  const int windows = (steps + params.smoothing_window_steps - 1) / params.smoothing_window_steps;
  std::vector<int> bounds = {0};
  for (int k = 0; k <= windows; ++k) {
    const int b = static_cast<int>(std::lround((k + shift) * steps / windows));
    if (b > bounds.back() && b < steps) bounds.push_back(b);
  }
  bounds.push_back(steps);
  std::vector<Vec2> smoothed = {path.front()};
  for (std::size_t w = 0; w + 1 < bounds.size(); ++w) {
    const int first = bounds[w];
    const int last = bounds[w + 1];
    std::vector<Vec2> part(samples.begin() + first, samples.begin() + last + 1);
    ++result.windows;
    if (part.size() >= 3 && smooth_window(world, part, shape, params)) {
      ++result.windows_smoothed;
      smoothed.insert(smoothed.end(), part.begin() + 1, part.end());
    } else {
      // The input's own polyline between the window's ends (which lie on it).
      const std::vector<Vec2> kept = input.between(input.length() * first / steps,
                                                   input.length() * last / steps);
      smoothed.insert(smoothed.end(), kept.begin(), kept.end());
    }
  }
  smoothed.back() = path.back();
  return smoothed;
}

}  // namespace

SmoothingResult smooth_path(const World& world, const std::vector<Vec2>& waypoints,
                            const MovingShape& shape, const KomoParameters& params) {
  SmoothingResult result;
  result.path = waypoints;
  if (waypoints.size() < 3) {
    result.reason = "nothing to smooth: fewer than 3 points";
    return result;
  }
  for (int pass = 0; pass < params.smoothing_passes; ++pass) {
    result.path = smoothing_pass(world, result.path, shape, params,
                                 static_cast<double>(pass) / params.smoothing_passes, result);
  }
  result.smoothed = result.windows_smoothed > 0;
  if (result.windows_smoothed < result.windows) {
    result.reason = std::to_string(result.windows - result.windows_smoothed) + " of " +
                    std::to_string(result.windows) +
                    " windows penetrate when optimized: kept as given";
  }
  return result;
}

}  // namespace segman
