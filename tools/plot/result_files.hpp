// Reading what the benchmark writes, for the charts and the montage: table.csv (and the paper's
// scenes/paper/table1.csv, same columns) and runs.csv of a run folder.
//
// This reader depends on the column names only (extra columns are ignored, order is free), so
// the plots do not link the benchmark library and keep working when it adds a column:
//   table.csv: task, paper_name, category, planner, mean_s, std_s, solved_pct, pnp_count, and
//              optionally agent_path_m, wall_clearance_mean_m and duration_s
//   runs.csv : task, paper_name, category, planner, repeat, seed, status, time_s, pnp,
//              plan_file (relative to the run folder), and optionally reason, agent_path_m and
//              wall_clearance_m and duration_s
//   suite.csv: grouping, group, planner, solved_pct, median_s, and optionally p90_s
// An empty cell (or "-") of a numeric column means "no value" (a task no run solved).
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace segman::plot {

/// A parsed CSV file (RFC 4180: quoted fields, doubled quotes, CRLF or LF).
struct CsvTable {
  std::string file;
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  /// Index of the column `name`; InputError(file, name, "missing column") if absent.
  std::size_t column(std::string_view name) const;
  bool has_column(std::string_view name) const;
};

/// Parses CSV text with the benchmark's reader (benchmark/csv.hpp); `file` names it in errors. A
/// row with a different number of fields than the header is an InputError(file, "line N", ...),
/// except an incomplete last row without its line break (a writer killed mid-row), which is
/// dropped; a complete one is kept (UnterminatedRow::KeepIfComplete). No header: InputError.
CsvTable parse_csv(std::string_view text, const std::string& file);
CsvTable read_csv(const std::filesystem::path& path);

/// One row of table.csv.
struct ResultRow {
  std::string task, paper_name, category, planner;
  std::optional<double> mean_s, std_s;
  double solved_pct = 0.0;
  std::optional<double> pnp_count;
  std::optional<double> agent_path_m;
  std::optional<double> wall_clearance_mm;  ///< table.csv's wall_clearance_mean_m, in millimetres
  std::optional<double> duration_s;         ///< table.csv's duration_s
};
std::vector<ResultRow> read_result_table(const std::filesystem::path& path);

/// One row of runs.csv.
struct RunRow {
  std::string task, paper_name, category, planner, status, plan_file, reason;
  int repeat = 0;
  std::uint64_t seed = 0;
  std::optional<double> time_s;
  std::optional<double> pnp;
  std::optional<double> agent_path_m;
  std::optional<double> wall_clearance_mm;  ///< runs.csv's wall_clearance_m, in millimetres
  std::optional<double> duration_s;         ///< runs.csv's duration_s
  bool solved() const { return status == "solved"; }
};
/// A missing runs.csv reads as no runs.
std::vector<RunRow> read_runs(const std::filesystem::path& path);

/// One row of suite.csv (the generated suite's summary): a planner's runs of one group.
struct SuiteRow {
  std::string grouping, group, planner;
  double solved_pct = 0.0;
  std::optional<double> median_s, p90_s;
};
/// A missing suite.csv reads as no rows.
std::vector<SuiteRow> read_suite_summary(const std::filesystem::path& path);

}  // namespace segman::plot
