#include "benchmark/suite_summary.hpp"

#include "benchmark/csv.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <numeric>

namespace segman::benchmark {

namespace {

std::optional<double> median(std::vector<double> values) {
  if (values.empty()) return std::nullopt;
  std::sort(values.begin(), values.end());
  const std::size_t n = values.size();
  return n % 2 == 1 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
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
  std::vector<int> movables;
  for (const RunRecord& r : records) {
    const auto task = tasks.find(r.run.task);
    if (task == tasks.end()) continue;
    extend(planners, r.run.planner);
    extend(families, task->second.family);
    if (std::find(movables.begin(), movables.end(), task->second.movables) == movables.end())
      movables.push_back(task->second.movables);
  }
  std::sort(movables.begin(), movables.end());

  std::vector<SuiteSummaryRow> rows;
  const auto add = [&](const std::string& grouping, const std::string& group,
                       const auto& member) {
    for (const std::string& planner : planners) {
      SuiteSummaryRow row;
      row.grouping = grouping;
      row.group = group;
      row.planner = planner;
      std::vector<double> all, solved, pnp;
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
      }
      if (row.runs == 0) continue;
      row.tasks = static_cast<int>(seen.size());
      row.median_s = median(all);
      row.median_solved_s = median(solved);
      if (!pnp.empty())
        row.mean_pnp = std::accumulate(pnp.begin(), pnp.end(), 0.0) / static_cast<double>(pnp.size());
      rows.push_back(std::move(row));
    }
  };
  for (const std::string& family : families)
    add("family", family, [&](const SuiteTask& t) { return t.family == family; });
  for (const int count : movables)
    add("movables", std::to_string(count), [&](const SuiteTask& t) { return t.movables == count; });
  add("all", "all", [](const SuiteTask&) { return true; });
  return rows;
}

std::string suite_summary_csv(const std::vector<SuiteSummaryRow>& rows) {
  std::string out = csv_line({"grouping", "group", "planner", "tasks", "runs", "solved",
                              "solved_pct", "median_s", "median_solved_s", "mean_pnp"});
  for (const SuiteSummaryRow& r : rows)
    out += csv_line({r.grouping, r.group, r.planner, std::to_string(r.tasks), std::to_string(r.runs),
                     std::to_string(r.solved), fmt::format("{:.1f}", r.solved_pct()),
                     number(r.median_s, "{:.3f}"), number(r.median_solved_s, "{:.3f}"),
                     number(r.mean_pnp, "{:.2f}")});
  return out;
}

std::string suite_summary_markdown(const std::vector<SuiteSummaryRow>& rows,
                                   const std::string& title) {
  std::string out = "# " + title + "\n\n";
  out += "Median time counts every run (an unsolved one at its time, a timeout at the cutoff); "
         "PnP is the mean over solved runs.\n\n";
  out += "| by | group | planner | tasks | solved | median time (s) | median, solved (s) | PnP |\n";
  out += "|---|---|---|---:|---:|---:|---:|---:|\n";
  for (const SuiteSummaryRow& r : rows)
    out += fmt::format("| {} | {} | {} | {} | {}/{} ({:.1f} %) | {} | {} | {} |\n", r.grouping,
                       r.group, r.planner, r.tasks, r.solved, r.runs, r.solved_pct(),
                       number(r.median_s, "{:.2f}"), number(r.median_solved_s, "{:.2f}"),
                       number(r.mean_pnp, "{:.1f}"));
  return out;
}

}  // namespace segman::benchmark
