// The summary of a generated suite (segman_bench generate; docs/generator.md): per planner, the
// runs grouped by the scenes' family, by their number of movable obstacles and (when the suite
// holds more than one size) by the cells per side of their arena and (likewise) by their number of
// goal objects, with the solved share, the median and 90th-percentile planning time, the mean PnP
// count and the agent's mean travel; for the two numeric groupings
// also how the median grows from one group to the next (the local slope on a log-log plot).
// Written beside table.md as suite.md and suite.csv when the run's tasks include generated
// scenes; the per-task table stays as it is.
#pragma once

#include "benchmark/run_record.hpp"

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace segman::benchmark {

/// What the summary needs to know of a task's scene.
struct SuiteTask {
  std::string family;  ///< the generator record's family ("grid", "rooms", ...)
  int movables = 0;    ///< movable obstacles in the scene
  int cells = 0;       ///< cells per side of the generator's lattice (0: not recorded)
  int goals = 1;       ///< goal objects in the scene
};

struct SuiteSummaryRow {
  std::string grouping;  ///< "family", "movables", "cells", "goals" or "all"
  std::string group;     ///< the family name, the count of movable obstacles, cells or goal objects
  std::string planner;
  int tasks = 0;
  int runs = 0;
  int solved = 0;
  /// Median planning time over every run of the group, an unsolved run counted at its time
  /// (a timeout at the cutoff): the figure a user waits for, whatever the outcome.
  std::optional<double> median_s;
  /// 90th percentile over every run, counted as the median is (nearest rank: the
  /// ceil(0.9 n)-th smallest time).
  std::optional<double> p90_s;
  std::optional<double> median_solved_s;  ///< over solved runs only
  std::optional<double> mean_pnp;         ///< over solved runs
  std::optional<double> mean_agent_path_m;  ///< the agent's travel, over solved runs
  /// The plans' clearance to walls (runs.csv's wall_clearance_m), metres: mean and smallest over
  /// the solved runs that have it.
  std::optional<double> mean_wall_clearance_m, min_wall_clearance_m;
  double solved_pct() const { return runs > 0 ? 100.0 * solved / runs : 0.0; }
};

/// Rows for the runs of tasks in `tasks` (others are ignored): one per family and planner, then
/// one per movable-obstacle count and planner, then, when the tasks have more than one cell
/// count, one per cell count and planner, then likewise per goal-object count, then one "all"
/// row per planner. Families in the order
/// they first appear in `records`; counts ascending; planners in `planner_order`, then any others.
std::vector<SuiteSummaryRow> suite_summary(const std::vector<RunRecord>& records,
                                           const std::map<std::string, SuiteTask>& tasks,
                                           const std::vector<std::string>& planner_order);

/// How a planner's median time grows along a numeric grouping ("movables" or "cells"): between
/// two consecutive groups x0 < x1 (both > 0) with medians t0, t1 > 0, the exponent
/// ln(t1 / t0) / ln(x1 / x0), so t ~ x^slope there. A group at 0 movables has no place on a log
/// axis and starts no step. Timeouts count at the cutoff, so a slope flattens where the median
/// reaches it. After a grouping's steps, for each planner with at least three such groups, the
/// least-squares slope of ln t against ln x over all of them (`fitted`, from the smallest x to
/// the largest).
struct GrowthStep {
  std::string grouping, planner;
  int from = 0, to = 0;
  double slope = 0.0;
  bool fitted = false;
};
std::vector<GrowthStep> growth_steps(const std::vector<SuiteSummaryRow>& rows);

/// grouping,group,planner,tasks,runs,solved,solved_pct,median_s,p90_s,median_solved_s,mean_pnp,
/// mean_agent_path_m,mean_wall_clearance_m,min_wall_clearance_m
std::string suite_summary_csv(const std::vector<SuiteSummaryRow>& rows);
std::string suite_summary_markdown(const std::vector<SuiteSummaryRow>& rows, const std::string& title);

}  // namespace segman::benchmark
