// The stability test of a release (issue 2; the paper's stableOn): build a dynamic copy of the
// scene at a configuration and let Box2D take one step. Bodies that overlap anything are pushed
// apart by its position solver; bodies that merely touch stay where they are.
#pragma once

#include "scene/scene.hpp"
#include "world/world_parameters.hpp"

namespace segman {

/// The largest displacement (metres) of any body of `scene` in one Box2D step from `config`:
/// bodies dynamic (unit mass, no rotation, zero gravity: the world is seen from above), walls
/// static, the agent a static disc at config.agent. The copy is built
/// parameters.stability_length_scale times larger and the motion scaled back (see there why).
/// `config.bodies` must have one position per scene body.
double largest_release_motion(const Scene& scene, const Configuration& config, const WorldParameters& parameters);

}  // namespace segman
