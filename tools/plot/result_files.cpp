#include "plot/result_files.hpp"

#include "benchmark/csv.hpp"

#include "scene/input_error.hpp"
#include "scene/input_file.hpp"

#include <charconv>

namespace segman::plot {

std::size_t CsvTable::column(std::string_view name) const {
  for (std::size_t i = 0; i < header.size(); ++i)
    if (header[i] == name) return i;
  throw InputError(file, std::string(name), "missing column");
}

bool CsvTable::has_column(std::string_view name) const {
  for (const auto& h : header)
    if (h == name) return true;
  return false;
}

CsvTable parse_csv(std::string_view text, const std::string& file) {
  benchmark::CsvDocument doc =
      benchmark::parse_csv(text, file, benchmark::UnterminatedRow::KeepIfComplete);
  if (doc.header.empty()) throw InputError(file, "", "empty CSV file (no header)");
  CsvTable table;
  table.file = file;
  table.header = std::move(doc.header);
  table.rows = std::move(doc.rows);
  return table;
}

CsvTable read_csv(const std::filesystem::path& path) {
  return parse_csv(read_text_file(path), path.string());
}

namespace {

/// The cells of one row, by column name.
class CellReader {
 public:
  CellReader(const CsvTable& table, std::size_t row) : table_(table), row_(row) {}

  const std::string& text(std::string_view column) const {
    return table_.rows[row_][table_.column(column)];
  }
  /// The cell as a number; empty or "-": nullopt.
  template <typename Number = double>
  std::optional<Number> number(std::string_view column) const {
    const std::string& cell = text(column);
    if (cell.empty() || cell == "-") return std::nullopt;
    Number value{};
    const auto [end, error] = std::from_chars(cell.data(), cell.data() + cell.size(), value);
    if (error != std::errc() || end != cell.data() + cell.size())
      throw InputError(table_.file, "line " + std::to_string(row_ + 2) + ": " + std::string(column),
                       "not a number: " + quote(cell));
    return value;
  }

 private:
  const CsvTable& table_;
  std::size_t row_;
};

/// Reads `path` and checks that every column of `required` is there (also for a file without
/// rows, so a wrong file is noticed before a run has written its first row).
CsvTable read_with_columns(const std::filesystem::path& path,
                           std::initializer_list<std::string_view> required) {
  CsvTable table = read_csv(path);
  for (std::string_view column : required) table.column(column);
  return table;
}

/// The four columns table.csv and runs.csv share.
template <typename Row>
void read_task_columns(const CellReader& cells, Row& row) {
  row.task = cells.text("task");
  row.paper_name = cells.text("paper_name");
  row.category = cells.text("category");
  row.planner = cells.text("planner");
}

}  // namespace

std::vector<ResultRow> read_result_table(const std::filesystem::path& path) {
  const CsvTable table =
      read_with_columns(path, {"task", "paper_name", "category", "planner", "mean_s", "std_s",
                               "solved_pct", "pnp_count"});
  std::vector<ResultRow> rows;
  for (std::size_t r = 0; r < table.rows.size(); ++r) {
    const CellReader cells(table, r);
    ResultRow row;
    read_task_columns(cells, row);
    row.mean_s = cells.number("mean_s");
    row.std_s = cells.number("std_s");
    row.solved_pct = cells.number("solved_pct").value_or(0.0);
    row.pnp_count = cells.number("pnp_count");
    if (table.has_column("agent_path_m")) row.agent_path_m = cells.number("agent_path_m");
    if (table.has_column("wall_clearance_mean_m"))
      if (const auto m = cells.number("wall_clearance_mean_m")) row.wall_clearance_mm = *m * 1e3;
    if (table.has_column("duration_s")) row.duration_s = cells.number("duration_s");
    rows.push_back(std::move(row));
  }
  return rows;
}

std::vector<RunRow> read_runs(const std::filesystem::path& path) {
  if (!std::filesystem::exists(path)) return {};
  const CsvTable table =
      read_with_columns(path, {"task", "paper_name", "category", "planner", "repeat", "seed",
                               "status", "time_s", "pnp", "plan_file"});
  const bool has_reason = table.has_column("reason");
  std::vector<RunRow> rows;
  for (std::size_t r = 0; r < table.rows.size(); ++r) {
    const CellReader cells(table, r);
    RunRow row;
    read_task_columns(cells, row);
    row.repeat = cells.number<int>("repeat").value_or(0);
    row.seed = cells.number<std::uint64_t>("seed").value_or(0);
    row.status = cells.text("status");
    row.time_s = cells.number("time_s");
    row.pnp = cells.number("pnp");
    row.plan_file = cells.text("plan_file");
    if (has_reason) row.reason = cells.text("reason");
    if (table.has_column("agent_path_m")) row.agent_path_m = cells.number("agent_path_m");
    if (table.has_column("wall_clearance_m"))
      if (const auto m = cells.number("wall_clearance_m")) row.wall_clearance_mm = *m * 1e3;
    if (table.has_column("duration_s")) row.duration_s = cells.number("duration_s");
    rows.push_back(std::move(row));
  }
  return rows;
}

std::vector<SuiteRow> read_suite_summary(const std::filesystem::path& path) {
  if (!std::filesystem::exists(path)) return {};
  const CsvTable table =
      read_with_columns(path, {"grouping", "group", "planner", "solved_pct", "median_s"});
  std::vector<SuiteRow> rows;
  for (std::size_t r = 0; r < table.rows.size(); ++r) {
    const CellReader cells(table, r);
    SuiteRow row;
    row.grouping = cells.text("grouping");
    row.group = cells.text("group");
    row.planner = cells.text("planner");
    row.solved_pct = cells.number("solved_pct").value_or(0.0);
    row.median_s = cells.number("median_s");
    if (table.has_column("p90_s")) row.p90_s = cells.number("p90_s");
    rows.push_back(std::move(row));
  }
  return rows;
}

}  // namespace segman::plot
