#include "manipulation_plan/trajectory.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace segman {
namespace {

/// Samples closer in time than this are one sample, seconds: far below any sampling period.
constexpr double kSampleGap = 1e-7;

double cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

/// A line or a circular arc of a rounded path, with the speed cap on it.
struct Piece {
  bool arc = false;
  Vec2 start = Vec2::Zero();      ///< line: its first point
  Vec2 direction = Vec2::UnitX();  ///< line: unit direction
  Vec2 center = Vec2::Zero();     ///< arc
  double radius = 0.0, start_angle = 0.0, sweep = 0.0;  ///< arc (sweep signed, radians)
  double length = 0.0;
  double cap = 0.0;  ///< top speed on the piece

  Vec2 at(double s) const {
    if (!arc) return start + s * direction;
    const double angle = start_angle + (sweep > 0 ? 1.0 : -1.0) * s / radius;
    return center + radius * Vec2(std::cos(angle), std::sin(angle));
  }
};

/// The speed profile of one piece: from v0 up to the peak, cruising, down to v1.
struct Profile {
  double v0 = 0.0, v1 = 0.0, peak = 0.0, acceleration = 1.0;
  double accelerating_m = 0.0, cruising_m = 0.0;
  double duration = 0.0;

  Profile(double length, double v0_, double v1_, double cap, double a) : v0(v0_), v1(v1_), acceleration(a) {
    peak = std::min(cap, std::sqrt(std::max(0.0, (2 * a * length + v0 * v0 + v1 * v1) / 2)));
    peak = std::max({peak, v0, v1});
    accelerating_m = (peak * peak - v0 * v0) / (2 * a);
    const double decelerating_m = (peak * peak - v1 * v1) / (2 * a);
    cruising_m = std::max(0.0, length - accelerating_m - decelerating_m);
    duration = peak > 0.0 ? (peak - v0) / a + (peak - v1) / a + cruising_m / peak : 0.0;
  }
  /// Distance along the piece at time t (0 <= t <= duration).
  double distance(double t) const {
    const double t1 = (peak - v0) / acceleration;
    if (t <= t1) return v0 * t + acceleration * t * t / 2;
    const double t2 = t1 + (peak > 0.0 ? cruising_m / peak : 0.0);
    if (t <= t2) return accelerating_m + peak * (t - t1);
    const double tau = t - t2;
    return accelerating_m + cruising_m + peak * tau - acceleration * tau * tau / 2;
  }
};

/// The pieces of `path` with bends rounded within `deviation`, and the speed allowed at each
/// boundary between two pieces (boundary k before piece k; the last one after the last piece).
struct RoundedPath {
  std::vector<Piece> pieces;
  std::vector<double> boundary_speed;
};

RoundedPath round_path(const std::vector<Vec2>& raw, double speed, double acceleration, double deviation) {
  std::vector<Vec2> p;
  for (const Vec2& q : raw)
    if (p.empty() || (q - p.back()).norm() > 1e-12) p.push_back(q);
  RoundedPath rounded;
  if (p.size() < 2) return rounded;
  const std::size_t n = p.size();
  std::vector<double> length(n - 1);
  std::vector<Vec2> unit(n - 1);
  for (std::size_t i = 0; i + 1 < n; ++i) {
    length[i] = (p[i + 1] - p[i]).norm();
    unit[i] = (p[i + 1] - p[i]) / length[i];
  }
  // Tangent length s at each interior vertex: the arc leaves the vertex by s tan(theta / 4).
  std::vector<double> s(n, 0.0), theta(n, 0.0);
  for (std::size_t j = 1; j + 1 < n; ++j) {
    theta[j] = std::acos(std::clamp(unit[j - 1].dot(unit[j]), -1.0, 1.0));
    if (theta[j] < 1e-12 || theta[j] > M_PI - 1e-9) continue;  // straight on, or a reversal
    s[j] = std::min({deviation / std::tan(theta[j] / 4), length[j - 1] / 2, length[j] / 2});
  }
  bool stop = true;  // the speed at the next boundary must be 0
  const auto add = [&](Piece piece) {
    if (piece.length <= 0.0) return;
    const double before = rounded.pieces.empty() ? 0.0 : rounded.pieces.back().cap;
    rounded.boundary_speed.push_back(stop ? 0.0 : std::min(before, piece.cap));
    rounded.pieces.push_back(piece);
    stop = false;
  };
  Vec2 from = p[0];
  for (std::size_t j = 1; j < n; ++j) {
    const Vec2 to = j + 1 < n ? Vec2(p[j] - s[j] * unit[j - 1]) : p[j];
    Piece line;
    line.start = from;
    line.direction = unit[j - 1];
    line.length = (to - from).norm();
    line.cap = speed;
    add(line);
    if (j + 1 == n) break;
    if (s[j] > 0.0) {
      Piece arc;
      arc.arc = true;
      const double side = cross(unit[j - 1], unit[j]) > 0 ? 1.0 : -1.0;
      arc.radius = s[j] / std::tan(theta[j] / 2);
      arc.center = to + side * arc.radius * Vec2(-unit[j - 1].y(), unit[j - 1].x());
      const Vec2 r0 = to - arc.center;
      arc.start_angle = std::atan2(r0.y(), r0.x());
      arc.sweep = side * theta[j];
      arc.length = arc.radius * theta[j];
      arc.cap = std::min(speed, std::sqrt(acceleration * arc.radius));
      add(arc);
      from = p[j] + s[j] * unit[j];
    } else {
      from = p[j];
      if (theta[j] >= 1e-12) stop = true;  // a sharp corner (a reversal): through it at rest
    }
  }
  rounded.boundary_speed.push_back(0.0);
  // The fastest speeds the acceleration allows: forward from rest, then backward to rest.
  auto& v = rounded.boundary_speed;
  for (std::size_t k = 0; k < rounded.pieces.size(); ++k)
    v[k + 1] = std::min(v[k + 1], std::sqrt(v[k] * v[k] + 2 * acceleration * rounded.pieces[k].length));
  for (std::size_t k = rounded.pieces.size(); k-- > 0;)
    v[k] = std::min(v[k], std::sqrt(v[k + 1] * v[k + 1] + 2 * acceleration * rounded.pieces[k].length));
  return rounded;
}

std::pair<double, double> limits(const Segment& segment, const TrajectoryParameters& parameters) {
  if (segment.kind == Segment::Kind::Transfer)
    return {parameters.carrying_speed_mps, parameters.carrying_acceleration_mps2};
  return {parameters.agent_speed_mps, parameters.agent_acceleration_mps2};
}

/// Distance from q to the polyline `path`.
double polyline_distance(const Vec2& q, const std::vector<Vec2>& path) {
  double best = (q - path.front()).norm();
  for (std::size_t i = 1; i < path.size(); ++i) {
    const Vec2 d = path[i] - path[i - 1];
    const double dd = d.squaredNorm();
    const double t = dd > 0.0 ? std::clamp((q - path[i - 1]).dot(d) / dd, 0.0, 1.0) : 0.0;
    best = std::min(best, (path[i - 1] + t * d - q).norm());
  }
  return best;
}

std::string format(const char* pattern, double a, double b) {
  char buffer[160];
  std::snprintf(buffer, sizeof buffer, pattern, a, b);
  return buffer;
}

}  // namespace

double path_duration(const std::vector<Vec2>& path, double speed, double acceleration, double bend_deviation) {
  const RoundedPath rounded = round_path(path, speed, acceleration, bend_deviation);
  double duration = 0.0;
  for (std::size_t k = 0; k < rounded.pieces.size(); ++k)
    duration += Profile(rounded.pieces[k].length, rounded.boundary_speed[k], rounded.boundary_speed[k + 1],
                        rounded.pieces[k].cap, acceleration)
                    .duration;
  return duration;
}

TimedSegment time_segment(const Segment& segment, const TrajectoryParameters& parameters) {
  const auto [speed, acceleration] = limits(segment, parameters);
  const RoundedPath rounded = round_path(segment.agent_path, speed, acceleration, parameters.bend_deviation_m);
  TimedSegment timed;
  timed.samples.push_back({0.0, segment.agent_path.front(), std::nullopt});
  double start = 0.0;
  for (std::size_t k = 0; k < rounded.pieces.size(); ++k) {
    const Piece& piece = rounded.pieces[k];
    const Profile profile(piece.length, rounded.boundary_speed[k], rounded.boundary_speed[k + 1], piece.cap,
                          acceleration);
    const double end = start + profile.duration;
    for (auto k = static_cast<long long>(std::floor(start / parameters.sample_period_s)) + 1;; ++k) {
      const double t = static_cast<double>(k) * parameters.sample_period_s;
      if (t >= end - kSampleGap) break;
      if (t > timed.samples.back().t + kSampleGap)
        timed.samples.push_back({t, piece.at(std::min(piece.length, profile.distance(t - start))), std::nullopt});
    }
    // A piece too short to take time (a hair of a line between two arcs) adds no sample of its own.
    if (end > timed.samples.back().t + kSampleGap) timed.samples.push_back({end, piece.at(piece.length), std::nullopt});
    else timed.samples.back().agent = piece.at(piece.length);
    start = end;
  }
  timed.duration_s = start;
  // The last piece ends at the path's last point up to rounding: it is that point.
  timed.samples.back().agent = segment.agent_path.back();
  if (segment.kind == Segment::Kind::Transfer)
    for (TimedPoint& sample : timed.samples) sample.body = sample.agent + segment.offset;
  return timed;
}

TimedPlan time_plan(const Plan& plan, const TrajectoryParameters& parameters) {
  TimedPlan timed;
  for (const Segment& segment : plan.segments) {
    timed.segments.push_back(time_segment(segment, parameters));
    timed.duration_s += timed.segments.back().duration_s;
  }
  return timed;
}

std::optional<std::string> trajectory_mismatch(const Plan& plan, const TimedPlan& timed,
                                               const TrajectoryParameters& parameters) {
  constexpr double kLength = 1e-6, kTime = 1e-6;
  if (timed.segments.size() != plan.segments.size())
    return "the trajectory has " + std::to_string(timed.segments.size()) + " segments, the plan " +
           std::to_string(plan.segments.size());
  double total = 0.0;
  for (std::size_t k = 0; k < plan.segments.size(); ++k) {
    const Segment& segment = plan.segments[k];
    const TimedSegment& t = timed.segments[k];
    const std::string where = "segment " + std::to_string(k);
    if (t.samples.empty()) return where + ": no sample";
    if (segment.agent_path.empty()) return where + ": the plan's segment has no point";
    if (std::abs(t.samples.front().t) > kTime) return where + ": does not start at t = 0";
    if ((t.samples.front().agent - segment.agent_path.front()).norm() > kLength)
      return where + ": does not start at the segment's first point";
    if ((t.samples.back().agent - segment.agent_path.back()).norm() > kLength)
      return where + ": does not end at the segment's last point";
    if (std::abs(t.samples.back().t - t.duration_s) > kTime) return where + ": its last sample is not at its duration";
    const double speed = limits(segment, parameters).first;
    for (std::size_t i = 0; i < t.samples.size(); ++i) {
      const std::string at = where + " sample " + std::to_string(i);
      const double off = polyline_distance(t.samples[i].agent, segment.agent_path);
      if (off > parameters.bend_deviation_m + kLength)
        return at + format(": %.3g mm from the path (at most %.3g mm)", off * 1e3, parameters.bend_deviation_m * 1e3);
      if (segment.kind == Segment::Kind::Transfer) {
        if (!t.samples[i].body) return at + ": no carried body pose";
        if ((*t.samples[i].body - (t.samples[i].agent + segment.offset)).norm() > kLength)
          return at + ": the carried body is not at the agent plus the segment's offset";
      } else if (t.samples[i].body) {
        return at + ": a carried body pose in a transit";
      }
      if (i == 0) continue;
      const double dt = t.samples[i].t - t.samples[i - 1].t;
      if (!(dt > 0.0)) return at + ": time does not increase";
      const double chord = (t.samples[i].agent - t.samples[i - 1].agent).norm();
      if (chord > speed * dt + kLength)
        return at + format(": %.4g m/s from the previous sample (at most %.4g m/s)", chord / dt, speed);
    }
    total += t.duration_s;
  }
  if (std::abs(total - timed.duration_s) > kTime * static_cast<double>(1 + plan.segments.size()))
    return "the durations add up to " + format("%.6f s, the trajectory says %.6f s", total, timed.duration_s);
  return std::nullopt;
}

}  // namespace segman
