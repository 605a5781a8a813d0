// The charts of a run's results (paper Table I): planning time (mean +- standard deviation over
// solved runs, log scale, the single runs as dots; median and min-max of the runs where the
// standard deviation exceeds the mean), solved percentage, mean PnP count and, beyond the paper,
// the mean path length of the agent, per task, per planner of the run, each beside the paper's
// figures of the same planner where the paper has them
// (planner names compared by same_planner: our "segman" and "hmap" are the paper's "SeGMan" and
// "H-MaP").
#pragma once

#include "plot/bar_chart.hpp"
#include "plot/plot_parameters.hpp"
#include "plot/result_files.hpp"

#include <optional>
#include <string>
#include <vector>

namespace segman::plot {

/// What the charts are made of: our table.csv, the paper's table1.csv (may be empty) and our
/// runs.csv (may be empty: then no dots).
struct ResultData {
  std::vector<ResultRow> ours;
  std::vector<ResultRow> paper;
  std::vector<RunRow> runs;
};

/// Tasks in the order of `ours` (labelled with their paper names, grouped by category); series:
/// for each of our planners (in order of appearance) ours in palette colour i, then the paper's
/// of the same planner, if the paper has it, in that colour mixed with white by paper_tint.
BarChart time_chart(const ResultData& data, const ChartStyle& style);
BarChart solved_chart(const ResultData& data, const ChartStyle& style);
BarChart pnp_chart(const ResultData& data, const ChartStyle& style);
/// The agent's path length (the paper reports none: no paper series).
BarChart path_chart(const ResultData& data, const ChartStyle& style);
/// The plans' clearance to the walls, mm (mean over solved runs, each run a sample; the axis
/// goes below 0 when a plan penetrates within the validator's tolerance).
BarChart clearance_chart(const ResultData& data, const ChartStyle& style);
/// How long a robot takes to follow the plan, s (mean over solved runs; docs/clearance.md).
BarChart duration_chart(const ResultData& data, const ChartStyle& style);

/// How a generated suite scales (suite.csv, rows of one numeric `grouping`: "movables" or
/// "cells"): one group per value, ascending, one series per planner in order of appearance.
/// The time chart shows the median over every run (log scale) with a whisker up to the 90th
/// percentile; the solved chart the solved share. The groupings with at least two values.
std::vector<std::string> scaling_groupings(const std::vector<SuiteRow>& rows);
BarChart scaling_time_chart(const std::vector<SuiteRow>& rows, const std::string& grouping,
                            const ChartStyle& style);
BarChart scaling_solved_chart(const std::vector<SuiteRow>& rows, const std::string& grouping,
                              const ChartStyle& style);

/// One planner of a run (a planner variant of an ablation study is a planner of its own) over
/// all its runs in runs.csv, whatever the task: the figures of the planners' chart.
struct PlannerSummary {
  std::string planner;
  int runs = 0;
  int solved = 0;
  /// Median planning time over every run, an unsolved one counted at its time (a timeout at the
  /// cutoff), as suite.csv's median_s.
  std::optional<double> median_s;
  std::optional<double> median_solved_s;      ///< over the solved runs
  std::optional<double> mean_pnp;             ///< over the solved runs
  std::optional<double> median_agent_path_m;  ///< over the solved runs that record it
};
/// One summary per planner, in the order the planners first appear in `runs`.
std::vector<PlannerSummary> planner_summaries(const std::vector<RunRow>& runs);

/// The planners' chart as four panels, one group per planner: solved runs (a count; the axis up
/// to the most runs of one planner), median planning time (log scale; every run and the solved
/// runs, two series), mean PnP count and median agent path (both over the solved runs).
std::vector<BarChart> planner_charts(const std::vector<PlannerSummary>& summaries,
                                     const ChartStyle& style);

}  // namespace segman::plot
