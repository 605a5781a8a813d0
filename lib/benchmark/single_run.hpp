// One planning run, judged: what `segman_bench --scene T --seed S` does, and what the protocol
// runs in a child process per row of runs.csv.
//
// Only a validated plan is solved: a plan the planner claims is replayed by validate_plan
// (plan/validator.hpp) before it counts; a rejected plan is `invalid`. The protocol runner
// repeats that check itself on the plan file the child wrote (run_judgement.hpp), so a row's
// `solved` never rests on the child's word alone.
#pragma once

#include "benchmark/run_status.hpp"
#include "manipulation_plan/clearance.hpp"
#include "manipulation_plan/plan.hpp"
#include "planner/plan_shortening.hpp"
#include "planner/planner.hpp"
#include "time_breakdown/time_breakdown.hpp"
#include "scene/scene.hpp"

#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>

namespace segman::benchmark {

/// The planner registered as `name`; InputError("--planner", ...) naming the registered planners
/// when there is none.
std::unique_ptr<Planner> make_planner(const std::string& name);

/// The verdict on a plan a planner claims solves `scene`.
struct PlanVerdict {
  RunStatus status = RunStatus::Invalid;  ///< Solved or Invalid
  std::string reason;                     ///< the validator's first violation when Invalid
  int pnp = 0;
};
/// Invalid when the plan is for another task (plan/validator.hpp's task_mismatch) or the
/// validator rejects it.
PlanVerdict judge_claimed_plan(const Scene& scene, const Plan& plan);

/// What a solved plan measures besides its PnP count: its path lengths (plan/plan.hpp), a lower
/// bound of the agent's under the clearance margin `clearance_m` (motion/shortest_path.hpp), the
/// agent's path over that bound, its clearance (manipulation_plan/clearance.hpp) and its execution
/// duration (manipulation_plan/trajectory.hpp).
struct PlanMeasures {
  PlanLengths lengths;
  double agent_bound_m = 0.0;
  std::optional<double> agent_ratio;  ///< none when the bound is 0 (the agent does not move)
  PlanClearance clearance;
  /// How long a robot takes to follow it, s (manipulation_plan/trajectory.hpp, default limits).
  double duration_s = 0.0;
};
PlanMeasures measure_plan(const Scene& scene, const Plan& plan, double clearance_m);

/// How one planning run ended.
struct SingleRunResult {
  RunStatus status = RunStatus::Failed;  ///< Solved, Failed, Timeout or Invalid
  std::string reason;                    ///< why not solved; empty when solved
  double planning_time_s = 0.0;          ///< wall time of Planner::solve
  std::optional<Plan> plan;              ///< the claimed plan (Solved, Invalid, or late)
  std::optional<int> pnp;                ///< its PnP count
  /// Time spent shortening the plan (part of planning_time_s), and what it did; none when the
  /// shortening is off or there was nothing to shorten.
  double shortening_s = 0.0;
  std::optional<ShorteningCounts> shortening;
  std::optional<PlanMeasures> measures;  ///< its measures, when solved (not in the run report:
                                         ///< see save_run_report)
  /// Where the time went (time_breakdown/time_breakdown.hpp): the clocks and counters of the planning and
  /// the shortening, and the final validator's time. None in a report of an older build.
  std::optional<TimeBreakdown> profile;
};

/// Runs `planner` once on `scene` with `seed` and a deadline of `timeout_s` (<= 0: none), shortens
/// a solved plan (plan_shortening.hpp; the planning time includes it), then judges the outcome: a
/// claimed plan is validated (judge_claimed_plan); a claimed plan delivered after the deadline is
/// a timeout (the protocol counts runs past the cutoff as failures). The thread's TimeBreakdown is
/// reset when the run starts and copied into the result when it ends.
SingleRunResult plan_once(const Scene& scene, Planner& planner, const std::string& planner_name,
                          std::uint64_t seed, double timeout_s,
                          const PlanShorteningParameters& shortening = {});

/// The run report: how a child process hands its SingleRunResult (without the plan, which goes to
/// its own file) to the protocol runner. JSON:
///   {"status": "solved", "reason": "", "planning_time_s": 0.53, "pnp": 3, "shortening_s": 0.002,
///    "optimizer_s": 0.31, "rrt_s": 0.12, "validation_s": 0.02, "validator_s": 0.004,
///    "solver_runs": 9, "feasible_solver_runs": 7}
/// (pnp may be null; shortening_s is missing in reports of older builds: 0; the profile's fields
/// are missing in reports of older builds: no profile).
/// The runner measures the plan itself (measure_plan), on the plan file it re-validates.
void save_run_report(const SingleRunResult& result, const std::filesystem::path& file);
/// Reads a run report; InputError when missing or malformed. `plan` is left empty.
SingleRunResult load_run_report(const std::filesystem::path& file);

/// The one line the single run prints, e.g.
///   "corner seed=1 planner=segman solved time=0.532s pnp=3 path=7.12m ratio=1.04"
///   "corner seed=1 planner=diag-fail failed (diag-fail gives up on purpose) time=0.000s"
std::string single_run_line(const std::string& task, std::uint64_t seed,
                            const std::string& planner_name, const SingleRunResult& result);

}  // namespace segman::benchmark
