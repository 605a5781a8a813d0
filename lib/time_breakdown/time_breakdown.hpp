// Where a planning run's time went, the way OMPL benchmark logs carry per-run properties: the
// clocks and counters the optimizer, the Bi-RRT and the dense check add to while a run plans.
// benchmark::plan_once resets the profile when a run starts and reads it when it ends.
//
// One profile per thread: every run of the protocol plans in its own process
// (benchmark/child_process.hpp) on one thread, so a thread_local instance reset at the start of
// a run holds exactly that run's figures, with nothing passed through the planners' interfaces.
#pragma once

#include <array>
#include <chrono>

namespace segman {

struct TimeBreakdown {
  /// Wall time inside KOrderProgram::optimize, whole calls (seconds).
  double optimizer_s = 0.0;
  /// Wall time inside the Bi-RRT entry points (motion/bi_rrt.hpp: plan_path, plan_agent_path,
  /// plan_object_path), the lattice fallback and the free-space set-up included (seconds).
  double rrt_s = 0.0;
  /// Wall time of the dense checks that judge optimizer results (motion_penetrations,
  /// optimization/dense_refinement.hpp), seconds.
  double validation_s = 0.0;
  /// Wall time of the final plan validator on the claimed plan(s), after the planning clock
  /// stopped (benchmark::plan_once), seconds: not part of the planning time.
  double validator_s = 0.0;
  /// KOrderProgram::optimize calls, and those that ended within the constraint tolerance
  /// (Outcome::violation <= KomoParameters::resolve_violation: the refinement's own test for a
  /// run that need not be run again). A feasible run may still fail the dense check.
  int solver_runs = 0;
  int feasible_solver_runs = 0;
  /// Pick-and-place problems refused before any solver run (optimization/pick_and_place.hpp):
  /// attempts whose initial carry penetrates deeper than KomoParameters::max_initial_penetration
  /// (each saves the solver runs of one attempt), and problems with a hard placement where no
  /// grasp leaves the agent free at both ends of the carry (each saves every attempt), and
  /// attempts whose grasp the agent cannot get to from where it stands (PickAndPlaceProblem::
  /// reach_screen; each saves the solver runs of one attempt).
  int refused_penetrating_carries = 0;
  int refused_without_free_grasp = 0;
  int refused_unreachable_grasps = 0;
  /// Bi-RRT endpoints that were wedged against a contact and left by a contact exit
  /// (motion/bi_rrt.hpp, RrtParameters::contact_exit_length).
  int contact_exits = 0;
};

/// One field of TimeBreakdown as the run report, runs.csv (`column`) and the OMPL benchmark logs
/// (`ompl_property`) name it: every writer and reader goes through time_breakdown_fields(), so a
/// field added to TimeBreakdown is added in one place.
struct TimeBreakdownField {
  const char* column;
  const char* ompl_property;
  double TimeBreakdown::*clock = nullptr;  ///< a clock (seconds), or
  int TimeBreakdown::*count = nullptr;     ///< a counter
};
/// The fields in their column order.
inline constexpr std::array<TimeBreakdownField, 10> time_breakdown_fields() {
  return {{{"optimizer_s", "optimizer time", &TimeBreakdown::optimizer_s, nullptr},
           {"rrt_s", "rrt time", &TimeBreakdown::rrt_s, nullptr},
           {"validation_s", "validation time", &TimeBreakdown::validation_s, nullptr},
           {"validator_s", "validator time", &TimeBreakdown::validator_s, nullptr},
           {"solver_runs", "solver runs", nullptr, &TimeBreakdown::solver_runs},
           {"feasible_solver_runs", "feasible solver runs", nullptr,
            &TimeBreakdown::feasible_solver_runs},
           {"refused_penetrating_carries", "refused penetrating carries", nullptr,
            &TimeBreakdown::refused_penetrating_carries},
           {"refused_without_free_grasp", "refused without free grasp", nullptr,
            &TimeBreakdown::refused_without_free_grasp},
           {"refused_unreachable_grasps", "refused unreachable grasps", nullptr,
            &TimeBreakdown::refused_unreachable_grasps},
           {"contact_exits", "contact exits", nullptr, &TimeBreakdown::contact_exits}}};
}

/// The calling thread's profile.
TimeBreakdown& time_breakdown();
/// Zeroes the calling thread's profile: a run starts.
void reset_time_breakdown();

/// Adds the wall time of its scope to one clock of the calling thread's profile, or to any
/// other total (e.g. Phase II's search effort). A profile timer opened while another one of the
/// same clock is open adds nothing, so an entry point calling another (plan_agent_path calls
/// plan_path) is counted once.
class ScopedTimer {
 public:
  explicit ScopedTimer(double TimeBreakdown::*clock);
  explicit ScopedTimer(double& total);
  ~ScopedTimer();
  ScopedTimer(const ScopedTimer&) = delete;
  ScopedTimer& operator=(const ScopedTimer&) = delete;

 private:
  double TimeBreakdown::*clock_ = nullptr;  ///< the profile clock, if it is one
  double* total_ = nullptr;              ///< what the time is added to; null: an inner timer
  std::chrono::steady_clock::time_point start_;
};

}  // namespace segman
