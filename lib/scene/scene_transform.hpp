// The same puzzle turned, mirrored or moved: a rigid motion (or reflection) of the whole plane
// applied to every wall, body, part, goal and the agent (`segman_bench transform`). A general
// planner solves the result as it solves the original; the tests use it as a metamorphic check.
#pragma once

#include "scene/scene.hpp"

namespace segman {

struct PlaneTransform {
  double rotate_degrees = 0.0;  ///< counter-clockwise, about the arena's centre
  bool mirror = false;          ///< x -> -x about the arena's centre, before the turn
  Vec2 shift = Vec2::Zero();    ///< added last (metres)
};

/// `scene` moved by `t`. The arena becomes the bounding box of the moved arena (so every shape
/// stays inside it). Shapes keep their form: a box stays a box (its angle changes; a turn by a
/// multiple of 90 degrees keeps axis-aligned boxes axis-aligned, its extents swapped, computed
/// with exact sines and cosines); a mirrored polygon gets its vertices mirrored in its own frame
/// and their order reversed, so that they stay counter-clockwise. The task name gets a suffix
/// saying what was done (e.g. "maze-easy-rot30"), `source` the transform.
Scene transform_scene(const Scene& scene, const PlaneTransform& t);

/// Where the point `p` of `scene` goes under `t`: the motion transform_scene applies to it.
Vec2 transform_point(const Scene& scene, const PlaneTransform& t, const Vec2& p);
/// Where a direction or an offset of `scene` goes under `t` (turned and mirrored, not moved).
Vec2 transform_direction(const Scene& scene, const PlaneTransform& t, const Vec2& v);

}  // namespace segman
