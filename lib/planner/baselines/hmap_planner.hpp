// The H-MaP baseline of Table I (Cicek et al. 2024, paper ref. [2]; docs/design.md): the same
// sampling-based waypoint generation as SeGMan's Phase I, but every waypoint of the goal
// object's path is a subgoal, in order (no adaptive selection, no step doubling), and a simple
// obstacle-relocation strategy instead of Phase II.
//
// Choices where the paper is silent (README "Baselines"):
//  - Phase I's machinery is reused as it is (pick plan, object-as-agent Bi-RRT, pick-and-place,
//    regrasp transits, the granularity levels and outer iterations), with
//    SubgoalPolicy::EveryWaypoint: the planners differ only in what the paper says they differ in.
//    Waypoints are spread HmapParameters::kWaypointSpacing apart (0.1 m on the first level).
//  - Relocation (when Phase I is blocked, type 0 or 1): the blocked path is planned with every
//    movable obstacle deleted; each obstacle that path runs through is moved, in the order the
//    path meets them, to the nearest free position off the path (rings around the obstacle),
//    trying a few candidates by a soft pick-and-place (relocation.hpp). No search: the first
//    obstacle without a feasible candidate ends the run.
#pragma once

#include "planner/phase1/hybrid_manipulation.hpp"
#include "planner/planner.hpp"
#include "planner/segman_parameters.hpp"

#include <array>

namespace segman {

class ParameterVisitor;

struct HmapParameters {
  /// Phase I and the primitives (SeGMan's values), except the subgoal spacing below.
  SegmanParameters phase1 = with_waypoint_spacing(SegmanParameters{});
  /// Arc length between consecutive waypoints on each granularity level (metres). H-MaP's
  /// waypoint generation is dense: the paper reports 41-76 pick-and-places on paths of 4-7 m,
  /// ~0.1 m per waypoint; the finer levels resample as Phase I does, down to its finest spacing.
  static constexpr std::array<double, SegmanParameters::kGranularityLevels> kWaypointSpacing = {
      0.1, 0.07, 0.04};
  /// Rounds of relocation followed by Phase I before the run fails.
  int max_relocation_rounds = 3;
  /// Candidate positions of a relocated obstacle: rings of ring_step, 2 ring_step, ... around
  /// it (`rings` of them), ring_directions points each, nearest ring first (metres).
  double ring_step = 0.1;
  int rings = 12;
  int ring_directions = 16;
  /// Candidates tried per obstacle (a pick-and-place each), nearest first.
  int relocation_candidates = 6;
  /// Spacing of the points of the blocked path checked against obstacles (metres).
  double path_check_step = 0.02;

  static SegmanParameters with_waypoint_spacing(SegmanParameters p) {
    p.subgoal_spacing = kWaypointSpacing;
    p.subgoal_policy = SubgoalPolicy::EveryWaypoint;
    return p;
  }
};
/// The field table (parameter_table/parameter_table.hpp).
void visit_parameters(HmapParameters& p, ParameterVisitor& v);

class HmapPlanner final : public Planner {
 public:
  explicit HmapPlanner(HmapParameters params = {}) : params_(std::move(params)) {}
  std::string name() const override { return "hmap"; }
  PlanningOutcome solve(const Scene& scene, std::uint64_t seed, const Deadline& deadline) override;
  nlohmann::ordered_json parameters_json(bool describe = false) const override;
  MultiObjectParameters multi_object_parameters() const override {
    return params_.phase1.multi_object;
  }

  /// The goal object's subgoals over the last solve(): every reached one is one pick-and-place.
  const SubgoalCounts& subgoal_counts() const { return counts_; }
  /// Obstacles relocated in the last solve().
  int relocations() const { return relocations_; }

 private:
  HmapParameters params_;
  SubgoalCounts counts_;
  int relocations_ = 0;
};

}  // namespace segman
