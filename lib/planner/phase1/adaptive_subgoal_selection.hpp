// Algorithm 1 of the paper (Adaptive Subgoal Selection), separated from the geometry so that its
// step logic can be tested against a scripted feasibility oracle.
#pragma once

#include <functional>
#include <vector>

namespace segman {

/// The outcome of one run of Algorithm 1 over a waypoint path of the goal object.
struct SubgoalSelection {
  bool reached_goal = false;        ///< the last waypoint (the goal) was reached
  bool stopped = false;             ///< `should_stop` interrupted the run (deadline)
  std::vector<int> tried;           ///< waypoint indices tried, in order (line 3)
  std::vector<int> reached;         ///< waypoint indices reached, in order (line 8)
};

/// Runs Algorithm 1 on a path of `path_size` waypoints (index 0 = the goal object's current
/// position, path_size-1 = the goal) with step incrementation threshold `theta`.
///
/// `try_subgoal(from, to)` attempts one pick-and-place of the goal object from waypoint `from`
/// (the last one reached, p_prev) to waypoint `to` (line 5, KOMO(x_i)); it returns whether that
/// was feasible, and when it was the caller keeps the motion (it is appended to X_place).
/// `should_stop()` is polled before each attempt.
///
/// Faithful to the pseudocode: step starts at step_max (the goal is tried first); after a
/// success beta counts up and, once beta >= theta, every further success doubles the step
/// (capped at step_max); a failure resets beta, fails the run if the step is already 1, else
/// halves the step (integer division, at least 1) and retries from p_prev.
SubgoalSelection select_subgoals_adaptively(int path_size, int theta,
                                            const std::function<bool(int from, int to)>& try_subgoal,
                                            const std::function<bool()>& should_stop);

}  // namespace segman

namespace segman {

/// How the subgoals along an object path are chosen.
enum class SubgoalPolicy {
  Adaptive,       ///< Algorithm 1 (SeGMan): start at the goal, double/halve the step
  EveryWaypoint,  ///< H-MaP [2]: every waypoint in order, step 1 throughout
};

/// H-MaP's rule on the same interface: waypoints 1, 2, ..., path_size - 1 in order, each tried
/// once from the previous one; the run fails at the first infeasible waypoint.
SubgoalSelection select_every_subgoal(int path_size,
                                      const std::function<bool(int from, int to)>& try_subgoal,
                                      const std::function<bool()>& should_stop);

}  // namespace segman
