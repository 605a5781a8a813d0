#include "plot/result_charts.hpp"

#include "manipulation_plan/plan.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <functional>
#include <numeric>

namespace segman::plot {

namespace {

std::optional<double> median(std::vector<double> values) {
  if (values.empty()) return std::nullopt;
  std::sort(values.begin(), values.end());
  const std::size_t n = values.size();
  return n % 2 == 1 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

const ResultRow* find_row(const std::vector<ResultRow>& rows, const std::string& task,
                          const std::string& planner) {
  for (const ResultRow& row : rows)
    if (row.task == task && same_planner(row.planner, planner)) return &row;
  return nullptr;
}

/// How one chart reads a bar out of a table row, and the runs' samples of it.
struct Measure {
  std::function<std::optional<Bar>(const ResultRow&)> bar;
  std::function<std::optional<double>(const RunRow&)> sample;  ///< of a solved run
};

/// The groups and series every chart shares (see result_charts.hpp), filled by `measure`.
BarChart results_chart(const ResultData& data, const ChartStyle& style, const Measure& measure) {
  BarChart chart;
  std::vector<std::string> tasks, planners;
  for (const ResultRow& row : data.ours) {
    if (std::find(tasks.begin(), tasks.end(), row.task) == tasks.end()) {
      tasks.push_back(row.task);
      chart.groups.push_back(row.paper_name.empty() ? row.task : row.paper_name);
      chart.categories.push_back(row.category);
    }
    if (std::none_of(planners.begin(), planners.end(),
                     [&](const std::string& p) { return same_planner(p, row.planner); }))
      planners.push_back(row.planner);
  }
  for (std::size_t p = 0; p < planners.size(); ++p) {
    const Rgba colour = style.palette[p % style.palette.size()];
    // The paper's spelling of the planner when it has it.
    std::string name = planners[p];
    bool in_paper = false;
    for (const ResultRow& row : data.paper)
      if (same_planner(row.planner, planners[p])) {
        name = row.planner;
        in_paper = true;
        break;
      }
    BarSeries ours{name + " (this run)", colour, {}};
    BarSeries paper{name + " (paper)", mix(colour, Rgba::hex(0xFFFFFF), style.paper_tint), {}};
    for (const std::string& task : tasks) {
      const ResultRow* row = find_row(data.ours, task, planners[p]);
      std::optional<Bar> bar = row ? measure.bar(*row) : std::nullopt;
      if (bar)
        for (const RunRow& run : data.runs)
          if (run.task == task && same_planner(run.planner, planners[p]) && run.solved())
            if (const auto sample = measure.sample(run)) bar->samples.push_back(*sample);
      ours.bars.push_back(std::move(bar));
      const ResultRow* paper_row = find_row(data.paper, task, planners[p]);
      paper.bars.push_back(paper_row ? measure.bar(*paper_row) : std::nullopt);
    }
    chart.series.push_back(std::move(ours));
    // A measure the paper does not report gets no empty paper series in the legend.
    const bool paper_has_bars = std::any_of(paper.bars.begin(), paper.bars.end(),
                                            [](const std::optional<Bar>& bar) { return bar.has_value(); });
    if (in_paper && paper_has_bars) chart.series.push_back(std::move(paper));
  }
  return chart;
}

}  // namespace

BarChart time_chart(const ResultData& data, const ChartStyle& style) {
  BarChart chart = results_chart(
      data, style,
      {[](const ResultRow& row) -> std::optional<Bar> {
         if (!row.mean_s) return std::nullopt;
         return Bar{*row.mean_s, row.std_s, {}, {}};
       },
       [](const RunRow& run) { return run.time_s; }});
  // On a log axis mean - std <= 0 has no place: such a bar's error bar would run off the bottom
  // and say nothing of the spread. Where the single runs are known, it shows their median and
  // min-max instead (paper rows have no runs and keep mean +- std).
  bool any_range = false;
  for (BarSeries& series : chart.series)
    for (std::optional<Bar>& bar : series.bars) {
      if (!bar || !bar->error || *bar->error <= bar->value || bar->samples.empty()) continue;
      const auto [lowest, highest] = std::minmax_element(bar->samples.begin(), bar->samples.end());
      const BarRange range{*lowest, *highest};
      bar->value = *median(bar->samples);
      bar->error.reset();
      bar->range = range;
      any_range = true;
    }
  chart.title = any_range ? "Planning time per task (mean \u00B1 std over solved runs; median and "
                            "min-max where std > mean; log scale)"
                          : "Planning time per task (mean \u00B1 std over solved runs, log scale)";
  chart.y_label = "planning time (s)";
  chart.scale = AxisScale::Logarithmic;
  chart.missing_label = "not solved";
  chart.error_label = "mean \u00B1 std";
  chart.range_label = "median, min-max (std > mean)";
  return chart;
}

BarChart solved_chart(const ResultData& data, const ChartStyle& style) {
  BarChart chart = results_chart(
      data, style,
      {[](const ResultRow& row) -> std::optional<Bar> { return Bar{row.solved_pct, {}, {}, {}}; },
       [](const RunRow&) { return std::optional<double>(); }});
  chart.title = "Solved runs per task";
  chart.y_label = "solved (%)";
  chart.value_label_decimals = 0;  // a 0 % bar has no height: its label shows it
  chart.y_min = 0.0;
  chart.y_max = 100.0;
  return chart;
}

namespace {

/// A chart of a mean over solved runs, the runs as dots: `mean` of a table row, `sample` of a run.
BarChart mean_chart(const ResultData& data, const ChartStyle& style,
                    std::optional<double> ResultRow::*mean, std::optional<double> RunRow::*sample) {
  BarChart chart = results_chart(
      data, style,
      {[mean](const ResultRow& row) -> std::optional<Bar> {
         if (!(row.*mean)) return std::nullopt;
         return Bar{*(row.*mean), {}, {}, {}};
       },
       [sample](const RunRow& run) { return run.*sample; }});
  chart.value_label_decimals = 1;
  chart.missing_label = "not solved";
  return chart;
}

}  // namespace

BarChart pnp_chart(const ResultData& data, const ChartStyle& style) {
  BarChart chart = mean_chart(data, style, &ResultRow::pnp_count, &RunRow::pnp);
  chart.title = "Pick-and-place count per task (mean over solved runs; fewer is better)";
  chart.y_label = "PnP count";
  return chart;
}

BarChart path_chart(const ResultData& data, const ChartStyle& style) {
  BarChart chart = mean_chart(data, style, &ResultRow::agent_path_m, &RunRow::agent_path_m);
  chart.title = "Agent path length per task (mean over solved runs; shorter is better)";
  chart.y_label = "agent path (m)";
  return chart;
}

BarChart clearance_chart(const ResultData& data, const ChartStyle& style) {
  BarChart chart = mean_chart(data, style, &ResultRow::wall_clearance_mm, &RunRow::wall_clearance_mm);
  chart.title = "Plan clearance to the walls per task (mean over solved runs; below 0 = penetration)";
  chart.y_label = "wall clearance (mm)";
  chart.value_label_decimals = 2;
  double lowest = 0.0;
  for (const RunRow& run : data.runs)
    if (run.solved() && run.wall_clearance_mm) lowest = std::min(lowest, *run.wall_clearance_mm);
  if (lowest < 0.0) chart.y_min = std::floor(lowest);
  return chart;
}

BarChart duration_chart(const ResultData& data, const ChartStyle& style) {
  BarChart chart = mean_chart(data, style, &ResultRow::duration_s, &RunRow::duration_s);
  chart.title = "Execution duration per task (mean over solved runs; shorter is better)";
  chart.y_label = "duration (s)";
  return chart;
}

namespace {

/// The values of `grouping` in `rows`, ascending (numerically), and its planners.
std::pair<std::vector<std::string>, std::vector<std::string>> scaling_axes(
    const std::vector<SuiteRow>& rows, const std::string& grouping) {
  std::vector<std::string> groups, planners;
  for (const SuiteRow& row : rows) {
    if (row.grouping != grouping) continue;
    if (std::find(groups.begin(), groups.end(), row.group) == groups.end()) groups.push_back(row.group);
    if (std::find(planners.begin(), planners.end(), row.planner) == planners.end())
      planners.push_back(row.planner);
  }
  std::sort(groups.begin(), groups.end(), [](const std::string& a, const std::string& b) {
    return std::strtod(a.c_str(), nullptr) < std::strtod(b.c_str(), nullptr);
  });
  return {groups, planners};
}

BarChart scaling_chart(const std::vector<SuiteRow>& rows, const std::string& grouping,
                       const ChartStyle& style,
                       const std::function<std::optional<Bar>(const SuiteRow&)>& bar) {
  const auto [groups, planners] = scaling_axes(rows, grouping);
  BarChart chart;
  const std::string unit = grouping == "cells" ? " cells a side" : " movables";
  for (const std::string& group : groups) chart.groups.push_back(group + unit);
  for (std::size_t p = 0; p < planners.size(); ++p) {
    BarSeries series{planners[p], style.palette[p % style.palette.size()], {}};
    for (const std::string& group : groups) {
      const auto row = std::find_if(rows.begin(), rows.end(), [&](const SuiteRow& r) {
        return r.grouping == grouping && r.group == group && r.planner == planners[p];
      });
      series.bars.push_back(row == rows.end() ? std::nullopt : bar(*row));
    }
    chart.series.push_back(std::move(series));
  }
  return chart;
}

}  // namespace

std::vector<std::string> scaling_groupings(const std::vector<SuiteRow>& rows) {
  std::vector<std::string> groupings;
  for (const char* grouping : {"movables", "cells"})
    if (scaling_axes(rows, grouping).first.size() >= 2) groupings.push_back(grouping);
  return groupings;
}

BarChart scaling_time_chart(const std::vector<SuiteRow>& rows, const std::string& grouping,
                            const ChartStyle& style) {
  BarChart chart = scaling_chart(rows, grouping, style, [](const SuiteRow& row) -> std::optional<Bar> {
    if (!row.median_s || *row.median_s <= 0.0) return std::nullopt;
    Bar bar{*row.median_s, {}, {}, {}};
    if (row.p90_s) bar.range = BarRange{*row.median_s, *row.p90_s};
    return bar;
  });
  // Short enough for the narrowest chart (four groups): the timeouts' place is in the README.
  chart.title = std::string("Planning time against the ") +
                (grouping == "cells" ? "cells a side" : "number of movables") +
                " (median of all runs, log scale)";
  chart.y_label = "planning time (s)";
  chart.scale = AxisScale::Logarithmic;
  chart.range_label = "up to the 90th percentile";
  return chart;
}

BarChart scaling_solved_chart(const std::vector<SuiteRow>& rows, const std::string& grouping,
                              const ChartStyle& style) {
  BarChart chart = scaling_chart(rows, grouping, style, [](const SuiteRow& row) -> std::optional<Bar> {
    return Bar{row.solved_pct, {}, {}, {}};
  });
  chart.title = std::string("Solved runs against the ") +
                (grouping == "cells" ? "cells a side" : "number of movables");
  chart.y_label = "solved (%)";
  chart.value_label_decimals = 0;
  chart.y_min = 0.0;
  chart.y_max = 100.0;
  return chart;
}

std::vector<PlannerSummary> planner_summaries(const std::vector<RunRow>& runs) {
  std::vector<std::string> planners;
  for (const RunRow& run : runs)
    if (std::find(planners.begin(), planners.end(), run.planner) == planners.end())
      planners.push_back(run.planner);
  std::vector<PlannerSummary> summaries;
  for (const std::string& planner : planners) {
    PlannerSummary summary;
    summary.planner = planner;
    std::vector<double> all, solved, pnp, path;
    for (const RunRow& run : runs) {
      if (run.planner != planner) continue;
      ++summary.runs;
      if (run.time_s) all.push_back(*run.time_s);
      if (!run.solved()) continue;
      ++summary.solved;
      if (run.time_s) solved.push_back(*run.time_s);
      if (run.pnp) pnp.push_back(*run.pnp);
      if (run.agent_path_m) path.push_back(*run.agent_path_m);
    }
    summary.median_s = median(all);
    summary.median_solved_s = median(solved);
    if (!pnp.empty())
      summary.mean_pnp = std::accumulate(pnp.begin(), pnp.end(), 0.0) / static_cast<double>(pnp.size());
    summary.median_agent_path_m = median(path);
    summaries.push_back(std::move(summary));
  }
  return summaries;
}

std::vector<BarChart> planner_charts(const std::vector<PlannerSummary>& summaries,
                                     const ChartStyle& style) {
  const auto chart_of = [&](std::vector<std::pair<std::string, std::function<std::optional<double>(
                                                                   const PlannerSummary&)>>> series) {
    BarChart chart;
    for (const PlannerSummary& s : summaries) chart.groups.push_back(s.planner);
    for (std::size_t k = 0; k < series.size(); ++k) {
      BarSeries bars{series[k].first, style.palette[k % style.palette.size()], {}};
      for (const PlannerSummary& s : summaries) {
        const std::optional<double> value = series[k].second(s);
        bars.bars.push_back(value ? std::optional<Bar>(Bar{*value, {}, {}, {}}) : std::nullopt);
      }
      chart.series.push_back(std::move(bars));
    }
    chart.missing_label = "no solved run";
    return chart;
  };

  int most_runs = 0;
  bool equal_runs = true;
  for (const PlannerSummary& s : summaries) {
    equal_runs = equal_runs && (most_runs == 0 || s.runs == most_runs);
    most_runs = std::max(most_runs, s.runs);
  }
  BarChart solved = chart_of({{"solved runs", [](const PlannerSummary& s) {
                                 return std::optional<double>(s.solved);
                               }}});
  solved.title = equal_runs ? "Solved runs per planner (of " + std::to_string(most_runs) + " each)"
                            : "Solved runs per planner";
  solved.y_label = "solved runs";
  solved.value_label_decimals = 0;  // the differences are a few runs: the labels tell them
  solved.y_min = 0.0;
  solved.y_max = std::max(1, most_runs);

  BarChart time = chart_of(
      {{"every run (an unsolved one at its time)",
        [](const PlannerSummary& s) { return s.median_s; }},
       {"solved runs", [](const PlannerSummary& s) { return s.median_solved_s; }}});
  time.title = "Median planning time per planner (log scale)";
  time.y_label = "planning time (s)";
  time.scale = AxisScale::Logarithmic;
  time.value_label_decimals = 2;

  BarChart pnp = chart_of(
      {{"solved runs", [](const PlannerSummary& s) { return s.mean_pnp; }}});
  pnp.title = "Mean pick-and-place count per planner (solved runs; fewer is better)";
  pnp.y_label = "PnP count";
  pnp.value_label_decimals = 1;

  BarChart path = chart_of(
      {{"solved runs", [](const PlannerSummary& s) { return s.median_agent_path_m; }}});
  path.title = "Median agent path per planner (solved runs; shorter is better)";
  path.y_label = "agent path (m)";
  path.value_label_decimals = 1;
  return {solved, time, pnp, path};
}

}  // namespace segman::plot
