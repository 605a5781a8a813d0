// The results table in the layout of the paper's Table I: one row per task and planner with the
// mean and standard deviation of the planning time over solved runs, the solved percentage and
// the mean PnP count over solved runs, then what the paper does not report: the mean path
// lengths of the solved plans and the share of their planning time the optimizer took. Written as table.csv (the columns of the paper's table1.csv first,
// so the two can be joined) and table.md (ours beside the paper's figures).
#pragma once

#include "benchmark/run_record.hpp"

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace segman::benchmark {

struct TableRow {
  std::string task, paper_name, category, planner;
  std::optional<double> mean_s;     ///< mean planning time over solved runs (none solved: empty)
  std::optional<double> std_s;      ///< its sample standard deviation (n-1; 0 for one solved run)
  double solved_pct = 0.0;          ///< 100 * solved / runs
  std::optional<double> pnp_count;  ///< mean PnP count over solved runs
  /// Mean path lengths over the solved runs that have them (runs.csv's path columns), metres;
  /// empty when none has (a folder older than the columns, the paper's table).
  std::optional<double> agent_path_m, object_path_m, obstacle_path_m;
  /// Mean over the same runs of the agent's path over its lower bound (runs.csv's
  /// agent_path_ratio).
  std::optional<double> agent_path_ratio;
  /// Mean over the solved runs with a time breakdown of optimizer_s / time_s (0..1): how much of
  /// the planning the k-order optimizer took. Empty when none has one (an older folder).
  std::optional<double> optimizer_share;
  /// Mean and smallest over the solved runs that have them of runs.csv's wall_clearance_m and
  /// body_clearance_m (manipulation_plan/clearance.hpp), metres; empty when none has.
  std::optional<double> wall_clearance_mean_m, wall_clearance_min_m;
  std::optional<double> body_clearance_mean_m, body_clearance_min_m;
  /// Mean over the solved runs that have it of runs.csv's duration_s, seconds.
  std::optional<double> duration_s;
  // Not in table.csv (0 / empty when read back from a file):
  int runs = 0;
  std::map<RunStatus, int> statuses;
};

/// Mean and sample standard deviation (divisor n-1). One value: std 0, as the paper prints for a
/// single solved run (e.g. Four Blocks, Levit-Random: 877.18 ± 0.0 at 10 %). Empty input: nullopt.
struct SampleStatistics {
  double mean = 0.0;
  double standard_deviation = 0.0;
};
std::optional<SampleStatistics> sample_statistics(const std::vector<double>& values);

/// Aggregates runs per (task, planner). Rows follow `task_order`, then within a task
/// `planner_order`; tasks and planners not in those come after, in the order they first appear.
/// (The protocol passes its manifest's orders: runs finish in no fixed order.)
std::vector<TableRow> make_table(const std::vector<RunRecord>& records,
                                 const std::vector<std::string>& task_order,
                                 const std::vector<std::string>& planner_order = {});

/// The CSV text: header task,paper_name,category,planner,mean_s,std_s,solved_pct,pnp_count,
/// agent_path_m,object_path_m,obstacle_path_m,agent_path_ratio,optimizer_share,
/// wall_clearance_mean_m,wall_clearance_min_m,body_clearance_mean_m,body_clearance_min_m,duration_s.
std::string table_csv(const std::vector<TableRow>& rows);
/// Reads a table in that layout (the paper's table1.csv, without the columns after pnp_count, and
/// tables written before optimizer_share read with those empty); InputError on
/// malformed input.
std::vector<TableRow> read_table_csv(const std::filesystem::path& path);

/// The Markdown table: our figures, then for each row the paper's figures of the same planner
/// (names compared case-insensitively) or, when the paper has no such planner, of SeGMan.
/// `paper` may be empty (no paper columns). `title` becomes the heading.
std::string table_markdown(const std::vector<TableRow>& ours, const std::vector<TableRow>& paper,
                           const std::string& title);

}  // namespace segman::benchmark
