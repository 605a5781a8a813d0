#include "planner/multi_object/placement_facts.hpp"

#include "motion/free_space.hpp"
#include "motion/lattice_path.hpp"
#include "manipulation_plan/polyline.hpp"
#include "world/world.hpp"

#include <algorithm>

namespace segman {

namespace {

/// Whether body `body`, its origin at `at`, overlaps body `other` with its origin at `other_at`
/// (touching is no overlap).
bool bodies_overlap(const Scene& scene, int body, const Vec2& at, int other, const Vec2& other_at) {
  for (const NamedBox& a : scene.bodies[body].parts)
    for (const NamedBox& b : scene.bodies[other].parts)
      // Turned parts by their bounding boxes: a conservative overlap (axis_aligned_cover).
      if (rounded_box_distance(axis_aligned_cover(part_at(a, at)), axis_aligned_cover(part_at(b, other_at))) < 0.0)
        return true;
  return false;
}

bool route_crosses(const Scene& scene, int body, const std::vector<Vec2>& route, int other,
                   const Vec2& other_at) {
  return std::any_of(route.begin(), route.end(), [&](const Vec2& q) {
    return bodies_overlap(scene, body, q, other, other_at);
  });
}

/// The length of a lattice path, or the straight line when the lattice finds none (a start or
/// goal the disc does not fit at): the order only needs a comparable estimate.
double travel(const FreeSpace& space, const Vec2& from, const Vec2& to, const RrtParameters& rrt) {
  const LatticePath path = plan_lattice_path(space, from, to, rrt);
  return path.found ? path_length(path.waypoints) : (to - from).norm();
}

}  // namespace

PlacementFacts placement_facts(const Scene& scene, const std::vector<int>& objects,
                               const MultiObjectParameters& parameters) {
  const World world(scene);
  const std::vector<ObjectGoal> goals = scene.object_goals();
  const int n = static_cast<int>(objects.size());
  PlacementFacts facts;
  facts.objects = objects;
  facts.problem.objects = n;
  RrtParameters rrt;
  rrt.clearance = 0.0;  // routes and their lengths only: no motion of the plan follows these paths
  rrt.lattice_cell = parameters.lattice_cell;
  rrt.range = parameters.route_check_step;

  std::vector<int> bodies;
  for (const int k : objects) bodies.push_back(scene.body_index(goals[k].object));
  const BodyMask every = ~BodyMask{0};
  BodyMask placed = 0;
  for (std::size_t k = 0; k < goals.size(); ++k)
    if (std::find(objects.begin(), objects.end(), static_cast<int>(k)) == objects.end())
      placed |= body_bit(scene.body_index(goals[k].object));

  // Relaxed routes: through every movable body but the placed goal objects, if that is possible.
  for (int i = 0; i < n; ++i) {
    const Vec2& goal = goals[objects[i]].goal.center;
    LatticePath route;
    for (const BodyMask passable : {every & ~placed, every}) {
      const ObjectFreeSpace space(world, bodies[i], goal, ObjectSpaceOptions{passable, {}}, rrt);
      route = plan_lattice_path(space, scene.bodies[bodies[i]].position, goal, rrt);
      if (route.found || placed == 0) break;
    }
    facts.routes.push_back(route.found ? densify(route.waypoints, parameters.route_check_step)
                                       : std::vector<Vec2>{});
    facts.problem.carry.push_back(route.found ? path_length(route.waypoints)
                                              : (goal - scene.bodies[bodies[i]].position).norm());
  }

  // Precedences: i's route over j's goal puts i first; over j itself puts j first.
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      if (i == j || facts.routes[i].empty()) continue;
      if (route_crosses(scene, bodies[i], facts.routes[i], bodies[j], goals[objects[j]].goal.center))
        facts.problem.precedences.push_back({i, j, Precedence::Why::GoalOnRoute});
      if (route_crosses(scene, bodies[i], facts.routes[i], bodies[j], scene.bodies[bodies[j]].position))
        facts.problem.precedences.push_back({j, i, Precedence::Why::ObjectOnRoute});
    }

  // The agent's travel, every body removed.
  const AgentFreeSpace agent_space(world, every);
  facts.problem.reach_after.assign(n, std::vector<double>(n, 0.0));
  for (int j = 0; j < n; ++j) {
    const Vec2& object = scene.bodies[bodies[j]].position;
    facts.problem.reach_from_start.push_back(travel(agent_space, scene.agent.position, object, rrt));
    for (int i = 0; i < n; ++i)
      if (i != j)
        facts.problem.reach_after[i][j] =
            travel(agent_space, goals[objects[i]].goal.center, object, rrt);
  }
  return facts;
}

}  // namespace segman
