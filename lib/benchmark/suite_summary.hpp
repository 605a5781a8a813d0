// The summary of a generated suite (segman_bench generate; docs/generator.md): per planner, the
// runs grouped by the scenes' family and by their number of movable obstacles, with the solved
// share, the median planning time and the mean PnP count. Written beside table.md as suite.md and
// suite.csv when the run's tasks include generated scenes; the per-task table stays as it is.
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
};

struct SuiteSummaryRow {
  std::string grouping;  ///< "family" or "movables"
  std::string group;     ///< the family name, or the count of movable obstacles
  std::string planner;
  int tasks = 0;
  int runs = 0;
  int solved = 0;
  /// Median planning time over every run of the group, an unsolved run counted at its time
  /// (a timeout at the cutoff): the figure a user waits for, whatever the outcome.
  std::optional<double> median_s;
  std::optional<double> median_solved_s;  ///< over solved runs only
  std::optional<double> mean_pnp;         ///< over solved runs
  double solved_pct() const { return runs > 0 ? 100.0 * solved / runs : 0.0; }
};

/// Rows for the runs of tasks in `tasks` (others are ignored): one per family and planner, then
/// one per movable-obstacle count and planner, then one "all" row per planner. Families in the
/// order they first appear in `records`; planners in `planner_order`, then any others.
std::vector<SuiteSummaryRow> suite_summary(const std::vector<RunRecord>& records,
                                           const std::map<std::string, SuiteTask>& tasks,
                                           const std::vector<std::string>& planner_order);

/// grouping,group,planner,tasks,runs,solved,solved_pct,median_s,median_solved_s,mean_pnp
std::string suite_summary_csv(const std::vector<SuiteSummaryRow>& rows);
std::string suite_summary_markdown(const std::vector<SuiteSummaryRow>& rows, const std::string& title);

}  // namespace segman::benchmark
