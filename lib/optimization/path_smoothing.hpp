// Smoothing of a Bi-RRT path (docs/design.md "Primitives"; *ref*: "every RRT path is then smoothed by a short
// k-order optimization seeded with the waypoints"): the k-order cost between fixed endpoints with
// the no-penetration constraint of the moving shape (agent disc, carried box, or a body alone).
//
// The path is cut into windows of at most smoothing_window_steps steps, each optimized on its own
// between its fixed ends, in smoothing_passes passes with shifted window boundaries. (Chosen
// with SLSQP, whose cost grows with the cube of the variables:) a whole maze path needs ~100
// steps at the 5 cm a collision-tight solution requires (one problem of 40 steps over 4-9 m
// could smooth none of the object paths of Maze Hard, Wall and O-Room); windows keep every
// problem small, and a window that cannot be smoothed keeps its part of the input, so one tight
// passage does not cost the rest of the path its smoothing. Measured on 10 RRT paths each of
// Maze Hard, Wall, O-Room and Corner (agent and object-as-agent): every window smoothed, 1-8 ms
// per path, 10-20 % shorter.
#pragma once

#include "optimization/clearance.hpp"
#include "optimization/komo_parameters.hpp"
#include "world/world.hpp"

#include <string>
#include <vector>

namespace segman {

struct SmoothingResult {
  /// The smoothed path: optimized windows (each densely checked collision-free) joined with the
  /// input's own polyline wherever a window could not be smoothed. Same first and last point as
  /// the input.
  std::vector<Vec2> path;
  bool smoothed = false;     ///< at least one window was optimized
  int windows = 0;           ///< windows the path was cut into
  int windows_smoothed = 0;  ///< of which optimized (the others keep the input)
  std::string reason;        ///< why windows were kept (empty when all were smoothed)
};

/// Each pass resamples the path to evenly spaced steps about smoothing_step apart, cuts them into
/// windows of at most smoothing_window_steps steps and optimizes each with both ends fixed and
/// `shape` kept collision-free; a window is accepted when it passes the dense check (check_step,
/// penetration_tolerance, and shape.clearance when set). A path of fewer than 3 points is
/// returned as it is.
SmoothingResult smooth_path(const World& world, const std::vector<Vec2>& waypoints,
                            const MovingShape& shape, const KomoParameters& params);

}  // namespace segman
