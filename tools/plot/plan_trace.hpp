// What a plan does to the scene, in the terms the pictures draw (paper Fig. 6): one move per
// pick-and-place (the carried body's origin from pick-up to release), the agent's whole path,
// the configuration at the end, and the configuration at any point along the way (animation).
#pragma once

#include "manipulation_plan/plan.hpp"
#include "scene/scene.hpp"

#include <vector>

namespace segman::plot {

/// One transfer seen from the carried body.
struct BodyMove {
  int body = -1;             ///< index in Scene::bodies
  bool goal_object = false;  ///< a green arrow (o_goal) rather than a turquoise one (o in O)
  Vec2 from = Vec2::Zero();  ///< body origin when picked up: first agent point + offset
  Vec2 to = Vec2::Zero();    ///< body origin when released: last agent point + offset
};

struct PlanTrace {
  std::vector<BodyMove> moves;   ///< one per transfer, in plan order
  std::vector<Vec2> agent_path;  ///< all segments' agent paths joined (shared points once)
  Configuration final_configuration;
};

/// Follows `plan` from the scene's initial configuration. A transfer naming a body the scene
/// does not have is an InputError("plan", "segments[i].object", ...).
PlanTrace trace_plan(const Scene& scene, const Plan& plan);

/// The plan stopped after `fraction` (clamped to [0, 1]) of its agent path length.
struct PlanInstant {
  Configuration configuration;
  std::vector<Vec2> travelled;  ///< the agent path up to this point
  int carried_body = -1;        ///< the body being carried, or -1
};
PlanInstant plan_instant(const Scene& scene, const Plan& plan, double fraction);

/// Total length of the agent's path over all segments (metres).
double agent_path_length(const Plan& plan);

}  // namespace segman::plot
