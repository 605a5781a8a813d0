// A manipulation plan: the output of every planner and the input of the validator.
//
// A plan is an ordered list of segments. A transit moves the agent alone; a transfer moves the
// agent carrying one body rigidly (the body's origin stays at agent + offset). Each segment is a
// polyline of agent positions; consecutive segments share their end/start point. One transfer
// is one pick-and-place (PnP): the PnP count of a plan is its number of transfers.
#pragma once

#include "scene/scene.hpp"
#include "scene/scene_transform.hpp"

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace segman {

struct Segment {
  enum class Kind { Transit, Transfer };
  Kind kind = Kind::Transit;
  std::string object;            ///< carried body (transfer only)
  Vec2 offset = Vec2::Zero();    ///< body origin minus agent position while carried (transfer only)
  std::vector<Vec2> agent_path;  ///< agent positions, at least one point
};

struct Plan {
  static constexpr int kFormatVersion = 1;
  /// Largest plausible |coordinate| in metres (the arenas are ~4 m): beyond it a value is a typo
  /// or garbage. The JSON reader rejects it and the validator reports it, which also keeps every
  /// interpolation step count finite.
  static constexpr double kMaxCoordinate = 1e6;
  /// Most segments, and longest agent path (metres, all segments together), that the JSON reader
  /// accepts: the validator's work grows with both (a release per transfer, a check per
  /// centimetre), and the committed plans have at most 534 segments and 62 m.
  static constexpr std::size_t kMaxSegments = 100'000;
  static constexpr double kMaxPathLength = 1e4;
  std::string task;
  std::string planner;
  std::uint64_t seed = 0;
  double planning_time_s = 0.0;
  std::vector<Segment> segments;

  /// Number of transfers (pick-and-place segments).
  int pnp_count() const;
  /// Appends a segment, merging with the previous one when both are transits.
  void append(Segment segment);
};

/// Configurations of a plan's replay: element k is the configuration before segment k (element 0
/// is the scene's initial one, the last is after the whole plan). The carried body ends each
/// transfer at the transfer's last agent point plus its offset; a transfer of a body the scene
/// does not have moves nothing (the validator rejects such a plan).
std::vector<Configuration> configurations_along(const Scene& scene, const Plan& plan);

/// `plan` for the scene transform_scene(scene, t) makes: every agent point moved and every offset
/// turned (and mirrored) as the scene is.
Plan transform_plan(const Scene& scene, const Plan& plan, const PlaneTransform& t);

/// How far a plan moves things, metres: what anyone executing it pays besides its PnP count.
struct PlanLengths {
  double agent_m = 0.0;     ///< the agent's polyline over every segment
  double object_m = 0.0;    ///< the goal object's path: its transfers' agent polylines
  double obstacle_m = 0.0;  ///< every other carried body's path, added up
};
/// The three lengths of `plan` (a carried body translates rigidly with the agent, so its path in a
/// transfer is as long as the agent's).
PlanLengths plan_lengths(const Scene& scene, const Plan& plan);

/// Whether two planner names denote the same planner: compared case-insensitively and ignoring
/// '-', so that the paper's "SeGMan", "H-MaP" and "Levit-Random" (table1.csv) are this
/// project's "segman", "hmap" and "levit-random".
bool same_planner(const std::string& a, const std::string& b);

}  // namespace segman
