#include "planner/phase2/grasp_neighbourhood.hpp"

namespace segman {

GraspNeighbourhoodSpace::GraspNeighbourhoodSpace(const World& world, int body, BodyMask passable)
    : FreeSpace(world.scene().arena_min, world.scene().arena_max),
      world_(world),
      agent_space_(world, passable | body_bit(body)),
      body_(body),
      radius_(world.scene().agent.radius) {}

bool GraspNeighbourhoodSpace::is_free(const Vec2& q, double margin, double tolerance) const {
  // The neighbourhood is taken with the true disc (no margin): the motion check's margin only
  // makes the free space around it more conservative.
  return agent_space_.is_free(q, margin, tolerance) ||
         world_.disc_body_distance(q, radius_, body_).distance < 0.0;
}

PathResult plan_path_to_grasp_neighbourhood(const World& world, const Vec2& agent, int body,
                                            BodyMask passable, const RrtParameters& parameters) {
  return plan_path(GraspNeighbourhoodSpace(world, body, passable), agent,
                   world.body_position(body), parameters);
}

}  // namespace segman
