// The initial guess of a reach (pick-and-place phase 1): how the agent gets from where it is to a
// grasp of the object. When the agent already touches the object (the common case while
// following a path, Algorithm 1) and the new grasp is on another face, the straight segment runs
// through the object and SLSQP, starting deep inside it, rarely finds its way out; walking around
// the object's boundary is the natural regrasp motion.
#pragma once

#include "world/world.hpp"

#include <vector>

namespace segman {

/// A polyline from `start` to `grasp` for the agent disc of `radius`: the straight segment when
/// the disc stays clear of `body` along it, else the shorter way around the body's bounding box
/// grown by radius + `clearance` (through its corners).
std::vector<Vec2> reach_path_guess(const World& world, int body, double radius, double clearance,
                                   const Vec2& start, const Vec2& grasp);

}  // namespace segman
