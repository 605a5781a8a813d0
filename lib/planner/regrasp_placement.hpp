// One pick-and-place that may regrasp through the free space (paper IV-A, Algorithm 1 line 5, as
// this implementation solves it): the reach phase of a pick-and-place only bends the agent's
// motion locally, so where a carry needs the object grasped from another side (a turn in a
// corridor, an object against a wall) the agent first goes to that side by a Bi-RRT transit.
// SeGMan's Phase I places the goal object with it; the Levit baselines solve their
// subproblems with it, so that all planners share one pick-and-place solver.
#pragma once

#include "optimization/pick_and_place.hpp"
#include "planner/manipulation_state.hpp"
#include "planner/planner.hpp"
#include "planner/regrasp_route.hpp"
#include "planner/segman_parameters.hpp"

#include <functional>
#include <random>

namespace segman {

/// Vetoes a committed pick-and-place: the state it led to (the World is in its configuration).
using PlacementCheck = std::function<bool(const ManipulationState& placed)>;

/// Places problem.body towards problem.subgoal and commits the motion through the validator:
/// first `problem` as given (params.komo's attempts), then from each other free grasp of
/// ranked_grasps (farther than params.regrasp_min_distance from the agent) that a Bi-RRT transit
/// (params.pick_path) reaches, one attempt each. `screen` (optional) drops hopeless transits
/// without a Bi-RRT, and the first attempts' hopeless reaches without a solver run (unless
/// problem.reach_screen is set already); a placement `accept` (optional) refuses is undone. At
/// most `max_regrasps` pick-and-places from regrasped grasps (negative: every grasp). Returns
/// whether `state` was extended; the World is in the configuration of `state` on return.
bool place_with_regrasps(World& world, const Scene& scene, ManipulationState& state,
                         PickAndPlaceProblem problem, const SegmanParameters& params,
                         std::mt19937_64& rng, const Deadline& deadline,
                         const TransitScreen& screen, const PlacementCheck& accept,
                         int max_regrasps = -1);

/// Steps per phase of a pick-and-place of `body` from `agent` with a carry of `carry_length` on
/// granularity `level`: SegmanParameters::slices[level] at most, but no more than the longer of
/// the reach and the carry needs at slice_step per step (min_slices at least).
int pick_and_place_slices(const World& world, int body, const Vec2& agent, double carry_length,
                          int level, const SegmanParameters& params);

/// What following a regrasp-aware route did.
struct RouteFollowing {
  bool reached = false;  ///< the body got to the route's end
  int tried = 0;         ///< subgoals tried (Algorithm 1 line 3)
  int reached_subgoals = 0;
};

/// Follows `route` (regrasp_route.hpp) of `body` leg by leg: the agent goes to the leg's grasp
/// (a Bi-RRT transit), then Algorithm 1 at the finest granularity over the leg's subgoals, each
/// pick-and-place seeded with the leg's grasp (place_with_regrasps); the end of a leg must leave
/// the agent a way (`screen`) to the next leg's grasp. All or nothing: `state` is extended only
/// when the body reached the route's end; the World is in the configuration of `state` on return.
RouteFollowing follow_regrasp_route(World& world, const Scene& scene, ManipulationState& state,
                                    int body, const RegraspRoute& route,
                                    const SegmanParameters& params, std::mt19937_64& rng,
                                    const Deadline& deadline, const TransitScreen& screen);

}  // namespace segman
