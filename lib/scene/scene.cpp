#include "scene/scene.hpp"

namespace segman {

int Scene::body_index(std::string_view name) const {
  for (std::size_t i = 0; i < bodies.size(); ++i)
    if (bodies[i].name == name) return static_cast<int>(i);
  return -1;
}

int Scene::goal_object_index() const { return body_index(goal_object); }

std::vector<ObjectGoal> Scene::object_goals() const {
  std::vector<ObjectGoal> all{{goal_object, goal}};
  all.insert(all.end(), more_goals.begin(), more_goals.end());
  return all;
}

std::vector<int> Scene::movable_obstacle_indices() const {
  std::vector<int> indices;
  indices.reserve(movable_obstacles.size());
  for (const auto& name : movable_obstacles) indices.push_back(body_index(name));
  return indices;
}

Configuration Scene::initial_configuration() const {
  Configuration config;
  config.agent = agent.position;
  config.bodies.reserve(bodies.size());
  for (const auto& body : bodies) config.bodies.push_back(body.position);
  return config;
}

}  // namespace segman
