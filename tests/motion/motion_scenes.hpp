// Hand-built scenes for the motion tests, and the Maze Hard scene file.
#pragma once

#include "scene/scene.hpp"
#include "scene/scene_json.hpp"

#include <string>

namespace segman::test {

/// Maze Hard (scenes/maze.json): agent r = 0.18 at (0, 0), goal object 0.4 x 0.3 at (1.5, -0.5),
/// goal at (-1.5, 1.5) inside the maze room entered through a 0.45 m gap.
inline Scene maze_hard() { return load_scene(std::string(SEGMAN_SCENES_DIR) + "/maze.json"); }

inline NamedBox wall_box(const std::string& name, double x, double y, double sx, double sy,
                         double corner_radius = 0.02) {
  return NamedBox{name, RoundedBox{Vec2(x, y), Vec2(sx, sy), corner_radius}};
}

/// A one-part movable body: a box of sx x sy (corner radius 0.02) with its origin at (x, y).
inline Body box_body(const std::string& name, double x, double y, double sx, double sy) {
  return Body{name, Vec2(x, y), {NamedBox{name, RoundedBox{Vec2::Zero(), Vec2(sx, sy), 0.02}}}};
}

/// The 4.1 m arena with its four outer walls (0.1 m thick, centred on x, y = +-2), an agent of
/// radius 0.2 at the origin and a 0.3 x 0.3 goal object `obj` at (1.5, -1.5), goal at (-1.5, 1.5).
inline Scene empty_arena() {
  Scene scene;
  scene.task = "motion-test";
  scene.walls = {wall_box("outwall_right", 0.0, -2.0, 4.1, 0.1),
                 wall_box("outwall_back", 2.0, 0.0, 0.1, 4.1),
                 wall_box("outwall_left", 0.0, 2.0, 4.1, 0.1),
                 wall_box("outwall_front", -2.0, 0.0, 0.1, 4.1)};
  scene.agent.position = Vec2::Zero();
  scene.agent.radius = 0.2;
  scene.bodies = {box_body("obj", 1.5, -1.5, 0.3, 0.3)};
  scene.goal.center = Vec2(-1.5, 1.5);
  return scene;
}

/// The arena split by a wall along x = 0 from the bottom wall up to y = 1.3, leaving one passage
/// 0.65 m wide at the top (y in [1.3, 1.95]) between the left half and the right half. Obstacle
/// body `obj1` (0.3 x 0.6 at (0, 1.6), spanning y 1.3..1.9) closes it: 0.05 m remain to the outer
/// wall, and the agent (r = 0.2) needs 0.4 m. The agent starts in the left half at (-1, 0).
inline Scene blocked_corridor() {
  Scene scene = empty_arena();
  scene.agent.position = Vec2(-1.0, 0.0);
  scene.walls.push_back(wall_box("divider", 0.0, -0.325, 0.1, 3.25));
  scene.bodies.push_back(box_body("obj1", 0.0, 1.6, 0.3, 0.6));
  scene.movable_obstacles = {"obj1"};
  return scene;
}

/// The agent at the origin enclosed by four walls: a 0.6 m square room (inner faces at +-0.3).
inline Scene walled_in_agent() {
  Scene scene = empty_arena();
  scene.walls.push_back(wall_box("cell_bottom", 0.0, -0.35, 0.8, 0.1));
  scene.walls.push_back(wall_box("cell_top", 0.0, 0.35, 0.8, 0.1));
  scene.walls.push_back(wall_box("cell_left", -0.35, 0.0, 0.1, 0.8));
  scene.walls.push_back(wall_box("cell_right", 0.35, 0.0, 0.1, 0.8));
  return scene;
}

}  // namespace segman::test
