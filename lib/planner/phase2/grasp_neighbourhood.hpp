// The grasp neighbourhood of a body: where the agent's disc overlaps it. A Bi-RRT of the agent
// into that neighbourhood is the cheap question behind "can the agent reach this object?"
// (docs/design.md "Phase II": type-0 preliminary elimination with the goal object passable, and the
// necessary condition Phase II checks before paying for a pick plan).
//
// A path enters the neighbourhood through its boundary, where the disc touches the body without
// penetrating anything else (the path was free up to there): a touch configuration, i.e. a
// grasp in the sense of the paper's touch constraint, that the agent can reach. So the path
// exists iff some grasp of the body is reachable, whichever side it is on (a single goal point
// beside the body would have to guess the side). The path ends at the body's centre, which is
// in the neighbourhood whatever surrounds the body.
#pragma once

#include "motion/bi_rrt.hpp"
#include "motion/free_space.hpp"
#include "world/world.hpp"

namespace segman {

/// Agent space (walls and bodies except `passable` and `body`) in which every position where
/// the disc overlaps `body` is free as well.
class GraspNeighbourhoodSpace final : public FreeSpace {
 public:
  GraspNeighbourhoodSpace(const World& world, int body, BodyMask passable);
  bool is_free(const Vec2& q, double margin = 0.0, double tolerance = 0.0) const override;

 private:
  const World& world_;
  AgentFreeSpace agent_space_;
  int body_;
  double radius_;
};

/// A Bi-RRT path of the agent from `agent` into the grasp neighbourhood of `body`, ending at
/// the body's (current) centre, the bodies of `passable` removed.
PathResult plan_path_to_grasp_neighbourhood(const World& world, const Vec2& agent, int body,
                                            BodyMask passable, const RrtParameters& parameters);

}  // namespace segman
