#include "world/scene_check.hpp"

#include "scene/input_error.hpp"
#include "scene/scene_json.hpp"
#include "world/world.hpp"

#include <algorithm>
#include <cstdio>
#include <optional>
#include <vector>

namespace segman {
namespace {

/// "wall 'w3'", "body 'obj2'", or "body 'obj1' (part 'obj1_s1')" for a part of a compound body.
std::string describe(const Scene& scene, const ShapeRef& ref) {
  if (ref.kind == ShapeRef::Kind::Wall) return "wall " + quote(scene.walls[ref.index].name);
  const Body& body = scene.bodies[ref.index];
  std::string text = "body " + quote(body.name);
  if (body.parts.size() > 1) text += " (part " + quote(body.parts[ref.part].name) + ")";
  return text;
}

/// The deepest of `found` that penetrates deeper than `tolerance`, if any.
std::optional<Proximity> deepest_overlap(const std::vector<Proximity>& found, double tolerance) {
  const auto deepest = std::min_element(found.begin(), found.end(), [](const Proximity& a, const Proximity& b) {
    return a.distance < b.distance;
  });
  if (deepest == found.end() || deepest->distance >= -tolerance) return std::nullopt;
  return *deepest;
}

/// "what it hits by N mm": the penetration of `overlap`, named for a message.
std::string overlap_depth(const Scene& scene, const Proximity& overlap) {
  char depth[32];
  std::snprintf(depth, sizeof depth, "%.3g", -overlap.distance * 1e3);
  return describe(scene, overlap.other) + " by " + depth + " mm";
}

std::string overlap_problem(const std::string& what, const Scene& scene, const Proximity& overlap) {
  return what + " overlaps " + overlap_depth(scene, overlap) + " in the initial state";
}

}  // namespace

void check_initial_state(const Scene& scene, const std::string& file, const WorldParameters& parameters) {
  if (scene.bodies.size() > static_cast<std::size_t>(kMaxBodies)) {
    throw InputError(file, "bodies",
                     std::to_string(scene.bodies.size()) + " bodies, at most " + std::to_string(kMaxBodies) + " supported");
  }
  const World world(scene, parameters);
  const double tolerance = parameters.initial_overlap_tolerance;
  std::vector<Proximity> found;

  world.disc_proximities(scene.agent.position, scene.agent.radius, 0, 0.0, found);
  if (const auto overlap = deepest_overlap(found, tolerance)) {
    throw InputError(file, "agent", overlap_problem("agent " + quote(scene.agent.name), scene, *overlap));
  }
  for (int i = 0; i < world.body_count(); ++i) {
    found.clear();
    world.body_proximities(i, scene.bodies[i].position, 0, 0.0, found);
    if (const auto overlap = deepest_overlap(found, tolerance)) {
      throw InputError(file, "bodies[" + std::to_string(i) + "]",
                       overlap_problem("body " + quote(scene.bodies[i].name), scene, *overlap));
    }
  }
  // Every goal object must fit at its goal among the walls (bodies there can be moved away).
  const std::vector<ObjectGoal> goals = scene.object_goals();
  for (std::size_t k = 0; k < goals.size(); ++k) {
    found.clear();
    world.body_proximities(scene.body_index(goals[k].object), goals[k].goal.center, 0, 0.0, found);
    std::erase_if(found, [](const Proximity& p) { return p.other.kind != ShapeRef::Kind::Wall; });
    if (const auto overlap = deepest_overlap(found, tolerance))
      throw InputError(file, goal_path(scene, k),
                       "goal object " + quote(goals[k].object) + " does not fit at its goal " +
                           quote(goals[k].goal.name) + ": it would overlap " +
                           overlap_depth(scene, *overlap));
  }
}

Scene load_task_scene(const std::filesystem::path& file) {
  Scene scene = load_scene(file);
  check_initial_state(scene, file.string());
  return scene;
}

}  // namespace segman
