// Bi-RRT (OMPL 1.5 RRTConnect, paper ref. [26]): collision-free waypoint paths in the agent space
// and in the object-as-agent space (docs/design.md). The pick plan connects the agent to a
// grasp with plan_agent_path; the object path (subgoals of the goal object) is plan_object_path.
//
// Validity: interior states are checked with the moving shape grown by motion_resolution / 2 at
// zero tolerance, states along a motion at most motion_resolution - 2 RrtParameters::clearance
// apart (OMPL's discrete motion validator), so every point of the returned polyline keeps at
// least that clearance from every obstacle (contact exits aside, see below). The
// start and the goal are checked with the true shape at RrtParameters::endpoint_tolerance, so an
// endpoint may touch an obstacle (a grasp touches its object).
//
// Determinism: each call seeds its own state sampler (and path simplifier) from
// RrtParameters::seed and ends a try on a sample cap, so the waypoints are a function of the
// inputs and the seed (the wall-clock budget is only a safety net, see RrtParameters).
//
// Smoothing the waypoints by a short k-order optimization (*ref*) is the caller's
// step; motion does not depend on optimization. A planner re-checks a modified path with
// path_is_free (free_space.hpp) on the same FreeSpace.
//
// Each entry point adds its wall time to the run's TimeBreakdown::rrt_s (time_breakdown/time_breakdown.hpp),
// once even when one calls another, so that a run report says how much of it went to paths.
#pragma once

#include "motion/free_space.hpp"
#include "motion/rrt_parameters.hpp"
#include "scene/scene.hpp"
#include "world/world.hpp"

#include <string>
#include <vector>

namespace segman {

/// The outcome of one Bi-RRT query.
struct PathResult {
  enum class Status { Found, StartInvalid, GoalInvalid, NoPathWithinBudget };
  Status status = Status::NoPathWithinBudget;
  bool found = false;             ///< status == Found
  std::vector<Vec2> waypoints;    ///< start ... goal when found (positions of the moving shape)
  std::string failure;            ///< "" when found, else "start invalid" / "goal invalid" /
                                  ///< "no path within budget"
  double seconds = 0.0;           ///< wall time of the whole call
  int tries = 0;                  ///< tries run (<= RrtParameters::tries)
  bool lattice = false;           ///< found by the lattice fallback (lattice_path.hpp)
  long lattice_expanded = 0;      ///< lattice points the fallback expanded (0: not run)
  bool disproved = false;         ///< a lattice test proved there is no path (lattice_path.hpp)
  long samples = 0;               ///< uniform samples drawn over all tries
  int contact_exits = 0;          ///< wedged endpoints left by a contact exit (0-2;
                                  ///< RrtParameters::contact_exit_length and
                                  ///< contact_exit_search_radius)
};

const char* to_string(PathResult::Status status);

/// A path of the agent disc (scene radius) from `start` to `goal` among the walls and every body
/// at its current World position except those in `passable`.
PathResult plan_agent_path(const World& world, const Vec2& start, const Vec2& goal,
                           BodyMask passable, const RrtParameters& parameters);

/// A path of body `body` (its origin) from its current World position to `goal` in the
/// object-as-agent space (ObjectFreeSpace): agent removed, footprint inflated away from the start
/// and the goal, the bodies of options.passable removed and options.blockers added.
PathResult plan_object_path(const World& world, int body, const Vec2& goal,
                            const ObjectSpaceOptions& options, const RrtParameters& parameters);

/// The query behind both: a path from `start` to `goal` in any free space: unless the lattice
/// disproof shows there is none (RrtParameters::disproof_first), the Bi-RRT tries, then, if they
/// all fail and RrtParameters::lattice_fallback is set, the lattice search. Throws
/// std::invalid_argument for non-positive range, resolution, tries, sample cap or time budget.
PathResult plan_path(const FreeSpace& space, const Vec2& start, const Vec2& goal,
                     const RrtParameters& parameters);

}  // namespace segman
