// Timed trajectories: how long a robot takes to follow a plan (docs/clearance.md, "Timed
// trajectories").
//
// Each segment's polyline is made smooth and timed:
//   - every bend is rounded by a circular arc tangent to both edges, leaving the polyline by at
//     most TrajectoryParameters::bend_deviation_m (towards the inside of the bend), and using at
//     most half of each edge;
//   - the speed follows the fastest profile under a speed limit and an acceleration limit: at rest
//     at the start and the end of every segment (a grasp and a release happen at rest), at most
//     sqrt(acceleration * radius) on an arc (the normal acceleration stays within the limit; the
//     tangential one is limited separately, so together they may reach sqrt(2) times the limit);
//   - the agent alone moves under the agent's limits, carrying under the carrying limits.
// The pieces are lines and arcs with a trapezoidal (or triangular) speed profile each, so the
// duration is exact, and positions at any time are exact too.
#pragma once

#include "manipulation_plan/plan.hpp"

#include <optional>
#include <string>
#include <vector>

namespace segman {

/// The limits of the time parametrisation. This project's choices: a slow indoor mobile base
/// (service robots move at 0.3-1 m/s), half as fast and as brisk when it pushes a body along.
struct TrajectoryParameters {
  /// The agent alone: top speed, m/s. 0.5 m/s.
  double agent_speed_mps = 0.5;
  /// The agent alone: largest acceleration (tangential, and normal on an arc), m/s^2. 0.5 m/s^2.
  double agent_acceleration_mps2 = 0.5;
  /// Carrying a body: top speed, m/s. Half the agent's: a held box must not slide off.
  double carrying_speed_mps = 0.25;
  /// Carrying a body: largest acceleration, m/s^2. Half the agent's, for the same reason.
  double carrying_acceleration_mps2 = 0.25;
  /// How far a rounded bend may leave the polyline, metres: well inside the 5 mm clearance
  /// margin, so the rounded trajectory keeps at least 4 mm where the path keeps 5 mm. 1 mm.
  double bend_deviation_m = 1e-3;
  /// Spacing in time of the samples written to a trajectory file, seconds (every piece's ends are
  /// written too). 0.1 s.
  double sample_period_s = 0.1;
};

/// One sample of a timed segment: the time since the segment started and the agent's position
/// (a carried body is at agent + the segment's offset).
struct TimedPoint {
  double t = 0.0;
  Vec2 agent = Vec2::Zero();
  std::optional<Vec2> body;  ///< the carried body's position (a transfer's samples only)
};

struct TimedSegment {
  double duration_s = 0.0;
  std::vector<TimedPoint> samples;  ///< t from 0 to duration_s, the segment's endpoints included
};

struct TimedPlan {
  double duration_s = 0.0;  ///< every segment's duration added up
  std::vector<TimedSegment> segments;
};

/// How long following `path` takes from rest to rest under `speed` (m/s) and `acceleration`
/// (m/s^2), its bends rounded within `bend_deviation` (metres). 0 for a path that does not move.
double path_duration(const std::vector<Vec2>& path, double speed, double acceleration, double bend_deviation);

/// The timed trajectory of `segment` (the carrying limits for a transfer), sampled every
/// `sample_period_s` and at the ends of each piece.
TimedSegment time_segment(const Segment& segment, const TrajectoryParameters& parameters = {});

/// Every segment of `plan`, timed.
TimedPlan time_plan(const Plan& plan, const TrajectoryParameters& parameters = {});

/// Whether `timed` is a trajectory of `plan` under `parameters`: one timed segment per segment,
/// times from 0 increasing to its duration, the first and last samples at the segment's endpoints,
/// every sample within bend_deviation_m of the segment's polyline, no faster between two samples
/// than the segment's speed limit, a transfer's carried body at agent + offset in every sample
/// (and no body in a transit's), and the durations adding up. Nothing when it is; otherwise what
/// is wrong, e.g. "segment 3 sample 17: 2.1 mm from the path (at most 1 mm)". Tolerances 1 um
/// and 1 us.
std::optional<std::string> trajectory_mismatch(const Plan& plan, const TimedPlan& timed,
                                               const TrajectoryParameters& parameters = {});

}  // namespace segman
