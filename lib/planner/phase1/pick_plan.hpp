// The pick plan (paper IV-A.1): a grasp configuration of an object found by the pick problem
// (trajectory optimization), connected to the agent by Bi-RRT. Phase I asks it for the goal
// object; Phase II asks it which obstacles the agent can reach (S_r of eq. 2).
#pragma once

#include "motion/reachability_grid.hpp"
#include "planner/planner.hpp"
#include "planner/segman_parameters.hpp"
#include "world/world.hpp"

#include <random>
#include <string>
#include <vector>

namespace segman {

struct PickPlan {
  bool found = false;
  std::vector<Vec2> agent_path;  ///< from the agent's position to the grasp (found only)
  int trials = 0;                ///< grasps tried
  std::string reason;            ///< why not found
};

/// Up to params.pick_plan_trials grasps of `body` (the first from the side facing the agent, the
/// others from random touch points), each connected from `agent` by Bi-RRT among the World's
/// current bodies except `passable`. Stops early when the deadline expires.
///
/// With a `grid` of the same configuration and mask, the trials start from the grasp sides in
/// the agent's free component instead (nearest first, then random touch points), and a grasp
/// outside it is dropped without a Bi-RRT: an object with a side beyond a gap the agent just
/// fits through (Wall's left end) otherwise draws its trials there and fails them all.
PickPlan find_pick_plan(const World& world, const Vec2& agent, int body, BodyMask passable,
                        const SegmanParameters& params, std::mt19937_64& rng,
                        const Deadline& deadline, const ReachabilityGrid* grid = nullptr);

}  // namespace segman
