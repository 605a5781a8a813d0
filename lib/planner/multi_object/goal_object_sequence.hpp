// Planning a scene with several goal objects (MO-SeGMan's scheme) with any single-object planner:
// choose the placement order (placement_facts.hpp, placement_order.hpp), then let the planner
// place one goal object at a time from where the previous placements left everything, the goal
// objects not yet placed being movable obstacles and the placed ones fixed. When no plan is found
// with them fixed, the planner may move placed ones too; any placed object it moved off its goal
// joins the objects still to place, and the rest is ordered anew from there.
//
// A single-object scene goes to the planner unchanged, so its plans are exactly the planner's.
#pragma once

#include "planner/multi_object/placement_facts.hpp"
#include "planner/planner.hpp"

#include <string>
#include <vector>

namespace segman {

/// One placement of a goal object, as it happened (for logs and reports).
struct GoalPlacement {
  std::string object;
  bool placed_objects_movable = false;  ///< the planner needed to move placed objects
  int segments = 0;                     ///< segments its plan added
};

struct SequenceReport {
  std::vector<int> first_order;  ///< the order chosen at the start (indices of object_goals())
  double estimated_travel = 0.0;  ///< that order's estimated agent travel, metres
  int dropped_precedences = 0;    ///< removed to break cycles
  int reorders = 0;               ///< orders chosen anew after a placed object was moved
  std::vector<GoalPlacement> placements;
};

/// The scene one placement is planned in: `scene` with its bodies and agent where `config` has
/// them, goal object `k` (index into scene.object_goals()) and its goal as the only goal, the
/// listed movable obstacles plus the goal objects in `movable` as movable obstacles.
Scene placement_scene(const Scene& scene, const Configuration& config, int k,
                      const std::vector<int>& movable);

/// Plans `scene` with `planner`: directly when it has one goal object, else one placement at a
/// time as described above. The outcome's plan starts at the scene's initial configuration.
/// `report`, when given, says what happened. `parameters` override the planner's own
/// (Planner::multi_object_parameters) when given.
PlanningOutcome plan_goal_objects(Planner& planner, const Scene& scene, std::uint64_t seed,
                                  const Deadline& deadline, SequenceReport* report = nullptr,
                                  const MultiObjectParameters* parameters = nullptr);

}  // namespace segman
