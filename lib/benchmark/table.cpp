#include "benchmark/table.hpp"

#include "benchmark/csv.hpp"
#include "manipulation_plan/plan.hpp"
#include "scene/input_error.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <numeric>

namespace segman::benchmark {

std::optional<SampleStatistics> sample_statistics(const std::vector<double>& values) {
  if (values.empty()) return std::nullopt;
  const double n = static_cast<double>(values.size());
  SampleStatistics s;
  s.mean = std::accumulate(values.begin(), values.end(), 0.0) / n;
  if (values.size() > 1) {
    double squares = 0.0;
    for (const double v : values) squares += (v - s.mean) * (v - s.mean);
    s.standard_deviation = std::sqrt(squares / (n - 1.0));
  }
  return s;
}

std::vector<TableRow> make_table(const std::vector<RunRecord>& records,
                                 const std::vector<std::string>& task_order,
                                 const std::vector<std::string>& planner_order) {
  std::vector<std::string> tasks = task_order, planners = planner_order;
  for (const auto& r : records) {
    if (std::find(tasks.begin(), tasks.end(), r.run.task) == tasks.end()) tasks.push_back(r.run.task);
    if (std::find(planners.begin(), planners.end(), r.run.planner) == planners.end())
      planners.push_back(r.run.planner);
  }
  std::vector<TableRow> rows;
  for (const auto& task : tasks) {
    for (const auto& planner : planners) {
      TableRow row;
      std::vector<double> times, pnps, agent_paths, object_paths, obstacle_paths, ratios, shares;
      std::vector<double> wall_clearances, body_clearances, durations;
      for (const auto& r : records) {
        if (r.run.task != task || r.run.planner != planner) continue;
        row.task = task;
        row.planner = planner;
        row.paper_name = r.paper_name;
        row.category = r.category;
        ++row.runs;
        ++row.statuses[r.status];
        if (r.status != RunStatus::Solved) continue;
        times.push_back(r.time_s);
        if (r.pnp) pnps.push_back(*r.pnp);
        if (r.agent_path_m) agent_paths.push_back(*r.agent_path_m);
        if (r.object_path_m) object_paths.push_back(*r.object_path_m);
        if (r.obstacle_path_m) obstacle_paths.push_back(*r.obstacle_path_m);
        if (r.agent_path_ratio) ratios.push_back(*r.agent_path_ratio);
        if (r.profile && r.time_s > 0.0) shares.push_back(r.profile->optimizer_s / r.time_s);
        if (r.wall_clearance_m) wall_clearances.push_back(*r.wall_clearance_m);
        if (r.body_clearance_m) body_clearances.push_back(*r.body_clearance_m);
        if (r.duration_s) durations.push_back(*r.duration_s);
      }
      if (row.runs == 0) continue;
      if (const auto t = sample_statistics(times)) {
        row.mean_s = t->mean;
        row.std_s = t->standard_deviation;
      }
      if (const auto p = sample_statistics(pnps)) row.pnp_count = p->mean;
      const auto mean = [](const std::vector<double>& values) -> std::optional<double> {
        if (const auto s = sample_statistics(values)) return s->mean;
        return std::nullopt;
      };
      row.agent_path_m = mean(agent_paths);
      row.object_path_m = mean(object_paths);
      row.obstacle_path_m = mean(obstacle_paths);
      row.agent_path_ratio = mean(ratios);
      row.optimizer_share = mean(shares);
      const auto smallest = [](const std::vector<double>& values) -> std::optional<double> {
        if (values.empty()) return std::nullopt;
        return *std::min_element(values.begin(), values.end());
      };
      row.wall_clearance_mean_m = mean(wall_clearances);
      row.wall_clearance_min_m = smallest(wall_clearances);
      row.body_clearance_mean_m = mean(body_clearances);
      row.body_clearance_min_m = smallest(body_clearances);
      row.duration_s = mean(durations);
      row.solved_pct = 100.0 * static_cast<double>(times.size()) / row.runs;
      rows.push_back(std::move(row));
    }
  }
  return rows;
}

namespace {

const std::vector<std::string> kColumns{"task",  "paper_name", "category",   "planner",
                                        "mean_s", "std_s",     "solved_pct", "pnp_count"};
/// After the paper's columns; the paper's table1.csv has none of them, and tables written before
/// the time breakdown have no optimizer_share.
const std::vector<std::string> kOwnColumns{"agent_path_m", "object_path_m", "obstacle_path_m",
                                           "agent_path_ratio", "optimizer_share",
                                           "wall_clearance_mean_m", "wall_clearance_min_m",
                                           "body_clearance_mean_m", "body_clearance_min_m", "duration_s"};

std::string optional_number(const std::optional<double>& v, const char* format) {
  return v ? fmt::format(fmt::runtime(format), *v) : "";
}

std::optional<double> read_optional(const std::string& text, const std::string& file,
                                    std::size_t line, const std::string& column) {
  if (text.empty()) return std::nullopt;
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (end != text.c_str() + text.size() || !std::isfinite(v))
    throw InputError(file, fmt::format("line {} {}", line, column),
                     quote(text) + " is not a number");
  return v;
}

std::string time_cell(const TableRow& r, const char* format) {
  if (!r.mean_s) return "—";
  return fmt::format(fmt::runtime(format), *r.mean_s, r.std_s.value_or(0.0));
}

std::string percent_cell(double pct) {
  return std::abs(pct - std::round(pct)) < 1e-9 ? fmt::format("{:.0f}", pct)
                                                : fmt::format("{:.1f}", pct);
}

}  // namespace

std::string table_csv(const std::vector<TableRow>& rows) {
  std::vector<std::string> header = kColumns;
  header.insert(header.end(), kOwnColumns.begin(), kOwnColumns.end());
  std::string text = csv_line(header);
  for (const auto& r : rows)
    text += csv_line({r.task, r.paper_name, r.category, r.planner, optional_number(r.mean_s, "{:.4f}"),
                      optional_number(r.std_s, "{:.4f}"), fmt::format("{:.4g}", r.solved_pct),
                      optional_number(r.pnp_count, "{:.4g}"),
                      optional_number(r.agent_path_m, "{:.4f}"),
                      optional_number(r.object_path_m, "{:.4f}"),
                      optional_number(r.obstacle_path_m, "{:.4f}"),
                      optional_number(r.agent_path_ratio, "{:.4f}"),
                      optional_number(r.optimizer_share, "{:.4f}"),
                      optional_number(r.wall_clearance_mean_m, "{:.6f}"),
                      optional_number(r.wall_clearance_min_m, "{:.6f}"),
                      optional_number(r.body_clearance_mean_m, "{:.6f}"),
                      optional_number(r.body_clearance_min_m, "{:.6f}"),
                      optional_number(r.duration_s, "{:.3f}")});
  return text;
}

std::vector<TableRow> read_table_csv(const std::filesystem::path& path) {
  const std::string file = path.string();
  const CsvDocument doc = read_csv_file(path);
  std::vector<std::size_t> column;
  for (const auto& name : kColumns) column.push_back(csv_column(doc, name, file));
  std::vector<TableRow> rows;
  for (std::size_t i = 0; i < doc.rows.size(); ++i) {
    const auto& f = doc.rows[i];
    const std::size_t line = i + 2;
    TableRow r;
    r.task = f[column[0]];
    r.paper_name = f[column[1]];
    r.category = f[column[2]];
    r.planner = f[column[3]];
    r.mean_s = read_optional(f[column[4]], file, line, kColumns[4]);
    r.std_s = read_optional(f[column[5]], file, line, kColumns[5]);
    const auto pct = read_optional(f[column[6]], file, line, kColumns[6]);
    if (!pct) throw InputError(file, fmt::format("line {} solved_pct", line), "missing");
    r.solved_pct = *pct;
    r.pnp_count = read_optional(f[column[7]], file, line, kColumns[7]);
    std::optional<double>* own_fields[] = {&r.agent_path_m, &r.object_path_m, &r.obstacle_path_m,
                                           &r.agent_path_ratio, &r.optimizer_share,
                                           &r.wall_clearance_mean_m, &r.wall_clearance_min_m,
                                           &r.body_clearance_mean_m, &r.body_clearance_min_m, &r.duration_s};
    for (std::size_t k = 0; k < kOwnColumns.size(); ++k)
      if (csv_has_column(doc, kOwnColumns[k]))
        *own_fields[k] = read_optional(f[csv_column(doc, kOwnColumns[k], file)], file, line,
                                       kOwnColumns[k]);
    rows.push_back(std::move(r));
  }
  return rows;
}

std::string table_markdown(const std::vector<TableRow>& ours, const std::vector<TableRow>& paper,
                           const std::string& title) {
  const auto paper_row = [&paper](const TableRow& r) -> const TableRow* {
    const TableRow* segman = nullptr;
    for (const auto& p : paper) {
      if (p.task != r.task) continue;
      if (same_planner(p.planner, r.planner)) return &p;
      if (same_planner(p.planner, "segman")) segman = &p;
    }
    return segman;
  };
  std::string md = "# " + title + "\n\n";
  md += "Time: mean ± sample standard deviation of the planning time over solved runs (s); "
        "PnP: mean pick-and-place count over solved runs; Agent, Object, Obstacles: mean path "
        "length over solved runs (m) of the agent, the goal object and the relocated obstacles "
        "together; Ratio: mean of the agent's path over its lower bound (the shortest paths "
        "between the same endpoints, 1 = nothing to gain); Optimizer %: mean share of the planning "
        "time spent in the k-order optimizer; Wall / Body clearance: mean and smallest over solved runs "
        "of the plan's exact clearance (mm) to the walls and to the bodies it does not hold, "
        "negative = penetration within the validator's tolerance; Duration: mean time a robot takes "
        "to follow the plan (s, docs/clearance.md); — : no run solved (or a folder older than the "
        "column).\n\n";
  const bool with_paper = !paper.empty();
  md += "| Task | Category | Planner | Runs | Solved % | Time (s) | PnP | Agent (m) | Object (m) | "
        "Obstacles (m) | Ratio | Optimizer % | Wall clearance (mm) | Body clearance (mm) | Duration (s) |";
  md += with_paper ? " Paper planner | Paper solved % | Paper time (s) | Paper PnP |\n" : "\n";
  md += "|---|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|";
  md += with_paper ? "---|---:|---:|---:|\n" : "\n";
  std::map<RunStatus, int> totals;
  int runs = 0;
  for (const auto& r : ours) {
    runs += r.runs;
    for (const auto& [status, n] : r.statuses) totals[status] += n;
    md += fmt::format("| {} | {} | {} | {} | {} | {} | {} |", r.paper_name.empty() ? r.task : r.paper_name,
                      r.category, r.planner, r.runs, percent_cell(r.solved_pct),
                      time_cell(r, "{:.3f} ± {:.3f}"),
                      r.pnp_count ? fmt::format("{:.1f}", *r.pnp_count) : "—");
    for (const auto& length : {r.agent_path_m, r.object_path_m, r.obstacle_path_m})
      md += " " + (length ? fmt::format("{:.2f}", *length) : std::string("—")) + " |";
    md += " " + (r.agent_path_ratio ? fmt::format("{:.3f}", *r.agent_path_ratio) : std::string("—")) + " |";
    md += r.optimizer_share ? fmt::format(" {:.0f} |", 100.0 * *r.optimizer_share) : " — |";
    const auto clearance_cell = [](const std::optional<double>& mean, const std::optional<double>& min) {
      if (!mean || !min) return std::string(" — |");
      return fmt::format(" {:.2f} / {:.2f} |", *mean * 1e3, *min * 1e3);
    };
    md += clearance_cell(r.wall_clearance_mean_m, r.wall_clearance_min_m);
    md += clearance_cell(r.body_clearance_mean_m, r.body_clearance_min_m);
    md += r.duration_s ? fmt::format(" {:.1f} |", *r.duration_s) : " — |";
    if (with_paper) {
      if (const TableRow* p = paper_row(r))
        md += fmt::format(" {} | {} | {} | {} |", p->planner, percent_cell(p->solved_pct),
                          time_cell(*p, "{:.2f} ± {:.2f}"),
                          p->pnp_count ? fmt::format("{}", *p->pnp_count) : "—");
      else
        md += " — | — | — | — |";
    }
    md += "\n";
  }
  md += fmt::format("\n{} runs", runs);
  for (const auto& [status, n] : totals) md += fmt::format(", {} {}", n, to_string(status));
  md += ".\n";
  return md;
}

}  // namespace segman::benchmark
