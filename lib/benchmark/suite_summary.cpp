#include "benchmark/suite_summary.hpp"

#include "benchmark/csv.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numeric>

namespace segman::benchmark {

namespace {

std::optional<double> median(std::vector<double> values) {
  if (values.empty()) return std::nullopt;
  std::sort(values.begin(), values.end());
  const std::size_t n = values.size();
  return n % 2 == 1 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

/// Nearest rank: the ceil(q n)-th smallest value.
std::optional<double> quantile(std::vector<double> values, double q) {
  if (values.empty()) return std::nullopt;
  std::sort(values.begin(), values.end());
  const auto rank = static_cast<std::size_t>(std::ceil(q * static_cast<double>(values.size())));
  return values[std::clamp<std::size_t>(rank, 1, values.size()) - 1];
}

/// The ascending distinct values of `value` over the tasks that `records` run.
template <class Value>
std::vector<int> counts_of(const std::vector<RunRecord>& records,
                           const std::map<std::string, SuiteTask>& tasks, Value value) {
  std::vector<int> counts;
  for (const RunRecord& r : records) {
    const auto task = tasks.find(r.run.task);
    if (task == tasks.end()) continue;
    const int v = value(task->second);
    if (std::find(counts.begin(), counts.end(), v) == counts.end()) counts.push_back(v);
  }
  std::sort(counts.begin(), counts.end());
  return counts;
}

void extend(std::vector<std::string>& order, const std::string& item) {
  if (std::find(order.begin(), order.end(), item) == order.end()) order.push_back(item);
}

std::string number(const std::optional<double>& value, const char* format) {
  return value ? fmt::format(fmt::runtime(format), *value) : std::string();
}

}  // namespace

std::vector<SuiteSummaryRow> suite_summary(const std::vector<RunRecord>& records,
                                           const std::map<std::string, SuiteTask>& tasks,
                                           const std::vector<std::string>& planner_order) {
  std::vector<std::string> planners = planner_order, families;
  for (const RunRecord& r : records) {
    const auto task = tasks.find(r.run.task);
    if (task == tasks.end()) continue;
    extend(planners, r.run.planner);
    extend(families, task->second.family);
  }
  const std::vector<int> movables =
      counts_of(records, tasks, [](const SuiteTask& t) { return t.movables; });
  const std::vector<int> cells = counts_of(records, tasks, [](const SuiteTask& t) { return t.cells; });
  const std::vector<int> goals = counts_of(records, tasks, [](const SuiteTask& t) { return t.goals; });

  std::vector<SuiteSummaryRow> rows;
  const auto add = [&](const std::string& grouping, const std::string& group,
                       const auto& member) {
    for (const std::string& planner : planners) {
      SuiteSummaryRow row;
      row.grouping = grouping;
      row.group = group;
      row.planner = planner;
      std::vector<double> all, solved, pnp, path, clearance;
      std::vector<std::string> seen;
      for (const RunRecord& r : records) {
        const auto task = tasks.find(r.run.task);
        if (task == tasks.end() || r.run.planner != planner || !member(task->second)) continue;
        extend(seen, r.run.task);
        ++row.runs;
        all.push_back(r.time_s);
        if (r.status != RunStatus::Solved) continue;
        ++row.solved;
        solved.push_back(r.time_s);
        if (r.pnp) pnp.push_back(*r.pnp);
        if (r.agent_path_m) path.push_back(*r.agent_path_m);
        if (r.wall_clearance_m) clearance.push_back(*r.wall_clearance_m);
      }
      if (row.runs == 0) continue;
      row.tasks = static_cast<int>(seen.size());
      row.median_s = median(all);
      row.p90_s = quantile(all, 0.9);
      row.median_solved_s = median(solved);
      const auto mean = [](const std::vector<double>& v) -> std::optional<double> {
        if (v.empty()) return std::nullopt;
        return std::accumulate(v.begin(), v.end(), 0.0) / static_cast<double>(v.size());
      };
      row.mean_pnp = mean(pnp);
      row.mean_agent_path_m = mean(path);
      row.mean_wall_clearance_m = mean(clearance);
      if (!clearance.empty()) row.min_wall_clearance_m = *std::min_element(clearance.begin(), clearance.end());
      rows.push_back(std::move(row));
    }
  };
  for (const std::string& family : families)
    add("family", family, [&](const SuiteTask& t) { return t.family == family; });
  for (const int count : movables)
    add("movables", std::to_string(count), [&](const SuiteTask& t) { return t.movables == count; });
  if (cells.size() > 1)
    for (const int count : cells)
      add("cells", std::to_string(count), [&](const SuiteTask& t) { return t.cells == count; });
  if (goals.size() > 1)
    for (const int count : goals)
      add("goals", std::to_string(count), [&](const SuiteTask& t) { return t.goals == count; });
  add("all", "all", [](const SuiteTask&) { return true; });
  return rows;
}

std::vector<GrowthStep> growth_steps(const std::vector<SuiteSummaryRow>& rows) {
  std::vector<GrowthStep> steps;
  for (const char* grouping : {"movables", "cells"}) {
    // Per planner, the points (ln x, ln t) of its groups in ascending order.
    std::vector<std::string> planners;
    std::map<std::string, std::vector<std::pair<int, double>>> points;
    for (const SuiteSummaryRow& r : rows) {
      if (r.grouping != grouping || !r.median_s || *r.median_s <= 0.0) continue;
      const int x = std::stoi(r.group);
      if (x <= 0) continue;
      extend(planners, r.planner);
      points[r.planner].emplace_back(x, *r.median_s);
    }
    for (const std::string& planner : planners) {
      const auto& p = points[planner];
      for (std::size_t i = 1; i < p.size(); ++i)
        steps.push_back({grouping, planner, p[i - 1].first, p[i].first,
                         std::log(p[i].second / p[i - 1].second) /
                             std::log(static_cast<double>(p[i].first) / p[i - 1].first),
                         false});
    }
    for (const std::string& planner : planners) {
      const auto& p = points[planner];
      if (p.size() < 3) continue;
      double mx = 0.0, my = 0.0;
      for (const auto& [x, t] : p) {
        mx += std::log(static_cast<double>(x));
        my += std::log(t);
      }
      mx /= static_cast<double>(p.size());
      my /= static_cast<double>(p.size());
      double sxy = 0.0, sxx = 0.0;
      for (const auto& [x, t] : p) {
        const double dx = std::log(static_cast<double>(x)) - mx;
        sxy += dx * (std::log(t) - my);
        sxx += dx * dx;
      }
      steps.push_back({grouping, planner, p.front().first, p.back().first, sxy / sxx, true});
    }
  }
  return steps;
}

std::string suite_summary_csv(const std::vector<SuiteSummaryRow>& rows) {
  std::string out = csv_line({"grouping", "group", "planner", "tasks", "runs", "solved",
                              "solved_pct", "median_s", "p90_s", "median_solved_s", "mean_pnp",
                              "mean_agent_path_m", "mean_wall_clearance_m", "min_wall_clearance_m"});
  for (const SuiteSummaryRow& r : rows)
    out += csv_line({r.grouping, r.group, r.planner, std::to_string(r.tasks), std::to_string(r.runs),
                     std::to_string(r.solved), fmt::format("{:.1f}", r.solved_pct()),
                     number(r.median_s, "{:.3f}"), number(r.p90_s, "{:.3f}"),
                     number(r.median_solved_s, "{:.3f}"), number(r.mean_pnp, "{:.2f}"),
                     number(r.mean_agent_path_m, "{:.2f}"), number(r.mean_wall_clearance_m, "{:.6f}"),
                     number(r.min_wall_clearance_m, "{:.6f}")});
  return out;
}

std::string suite_summary_markdown(const std::vector<SuiteSummaryRow>& rows,
                                   const std::string& title) {
  std::string out = "# " + title + "\n\n";
  out += "Median time counts every run (an unsolved one at its time, a timeout at the cutoff); "
         "PnP and the agent's path are means over solved runs; wall clearance: mean / smallest over "
         "solved runs of the plan's exact clearance to the walls (mm, negative = penetration).\n\n";
  out += "| by | group | planner | tasks | solved | median time (s) | 90th pct. (s) | "
         "median, solved (s) | PnP | agent path (m) | wall clearance (mm) |\n";
  out += "|---|---|---|---:|---:|---:|---:|---:|---:|---:|---:|\n";
  for (const SuiteSummaryRow& r : rows)
    out += fmt::format("| {} | {} | {} | {} | {}/{} ({:.1f} %) | {} | {} | {} | {} | {} | {} |\n",
                       r.grouping, r.group, r.planner, r.tasks, r.solved, r.runs, r.solved_pct(),
                       number(r.median_s, "{:.2f}"), number(r.p90_s, "{:.2f}"),
                       number(r.median_solved_s, "{:.2f}"), number(r.mean_pnp, "{:.1f}"),
                       number(r.mean_agent_path_m, "{:.1f}"),
                       r.mean_wall_clearance_m && r.min_wall_clearance_m
                           ? fmt::format("{:.2f} / {:.2f}", *r.mean_wall_clearance_m * 1e3, *r.min_wall_clearance_m * 1e3)
                           : std::string("—"));
  const std::vector<GrowthStep> steps = growth_steps(rows);
  if (steps.empty()) return out;
  out += "\n## Growth of the median time\n\n"
         "Between consecutive groups x0 < x1, the slope ln(t1 / t0) / ln(x1 / x0) of the median "
         "time t on a log-log plot (t ~ x^slope); a median at the cutoff flattens it. "
         "\"fit\": the least-squares slope over every group from x0 to x1.\n\n"
         "| by | from | to | planner | slope |\n|---|---:|---:|---|---:|\n";
  for (const GrowthStep& g : steps)
    out += fmt::format("| {} | {} | {} | {} | {:.2f}{} |\n", g.grouping, g.from, g.to, g.planner,
                       g.slope, g.fitted ? " (fit)" : "");
  return out;
}

}  // namespace segman::benchmark
