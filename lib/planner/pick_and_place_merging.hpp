// Merging pick-and-places: a plan-shortening pass after planning, the manipulation analogue of
// OMPL's path simplifier. Algorithm 1 keeps a halved step for theta successes before it doubles
// it again, and a granularity level, once reached, holds for the rest of the object path, so a
// solved plan often carries a body in several short pick-and-places where one would do: after a
// narrow stretch, the open room beyond it is crossed in 4 cm steps, each with its own reach.
//
// The pass replaces a run of consecutive pick-and-places of one body by a single carry along the
// same path of the body, holding it by the grasp of one of the old pick-and-places throughout.
// The body's path is known to be free, so only the agent's side of it is new, and the validator
// decides it; no optimizer runs. What comes after the run is rejoined by a Bi-RRT transit to
// where the old plan went on. Every other body moves as before, the end configuration is the
// same, and the whole shortened plan passes the validator before it replaces the old one: the
// pass can only make a valid plan shorter, never invalid. It is not part of the paper's SeGMan;
// SegmanParameters::merge_pick_and_places switches it off.
#pragma once

#include "manipulation_plan/plan.hpp"
#include "planner/planner.hpp"
#include "planner/segman_parameters.hpp"
#include "world/world.hpp"

#include <random>
#include <vector>

namespace segman {

struct MergeCounts {
  int attempts = 0;  ///< runs of pick-and-places tried as one carry
  int merged = 0;    ///< of them accepted: each removed at least one pick-and-place
};

/// Shortens `plan` (valid for `scene`) by merging runs of consecutive pick-and-places of one body
/// (transits between them allowed): from each pick-and-place in plan order, the farthest later one
/// of the same body that one carry reaches (the grasps of the old pick-and-places tried in order,
/// a new reach by Bi-RRT where the grasp is not the first one's). Stops early at the deadline,
/// with the plan as far as it got. The World is left in an unspecified configuration.
MergeCounts merge_pick_and_places(const Scene& scene, World& world, Plan& plan,
                                  const SegmanParameters& params, std::mt19937_64& rng,
                                  const Deadline& deadline);

}  // namespace segman
