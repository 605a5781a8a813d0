// The stability test of a release (docs/design.md "The world model"; the paper's stableOn): build a dynamic copy of the
// scene at a configuration and let Box2D take one step. Bodies that overlap anything are pushed
// apart by its position solver; bodies that merely touch stay where they are.
#pragma once

#include "scene/scene.hpp"
#include "world/world_parameters.hpp"

#include <vector>

namespace segman {

/// The largest displacement (metres) of any body of `scene` in one Box2D step from `config`:
/// bodies dynamic (unit mass, no rotation, zero gravity: the world is seen from above), walls
/// static, the agent a static disc at config.agent. The copy is built
/// parameters.stability_length_scale times larger and the motion scaled back (see there why).
/// `config.bodies` must have one position per scene body. Only the walls listed in `walls`
/// (indices into scene.walls, ascending) are built: stability_wall_margin() says which suffice.
double largest_release_motion(const Scene& scene, const Configuration& config, const WorldParameters& parameters,
                              const std::vector<int>& walls);

/// How close (metres) a wall's bounds must come to a body's bounds to take part in the step.
/// Box2D pairs two shapes only when their bounds, each fattened by b2_aabbExtension (0.1 m at
/// the copy's scale), overlap, so a wall farther than twice that from every body makes no
/// contact: leaving it out of the copy changes no contact, and keeps a scene of thousands of
/// walls from pairing every two of them in the step.
double stability_wall_margin(const WorldParameters& parameters);

}  // namespace segman
