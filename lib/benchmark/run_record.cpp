#include "benchmark/run_record.hpp"

#include "benchmark/csv.hpp"
#include "scene/input_error.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdlib>

namespace segman::benchmark {

const std::vector<std::string>& runs_csv_columns() {
  static const std::vector<std::string> columns = [] {
    std::vector<std::string> c{
        "task",   "paper_name", "category",     "planner",   "repeat", "seed", "status",
        "time_s", "wall_s",     "pnp",          "peak_rss_mib", "plan_file", "reason",
        "agent_path_m", "object_path_m", "obstacle_path_m", "agent_path_bound_m",
        "agent_path_ratio", "shortening_s"};
    for (const TimeBreakdownField& field : time_breakdown_fields()) c.emplace_back(field.column);
    c.emplace_back("wall_clearance_m");
    c.emplace_back("body_clearance_m");
    c.emplace_back("duration_s");
    return c;
  }();
  return columns;
}

namespace {

/// Columns added after the first run folders were written: a runs.csv may lack them.
bool optional_column(const std::string& column) {
  static const std::vector<std::string> added{"agent_path_m", "object_path_m", "obstacle_path_m",
                                              "agent_path_bound_m", "agent_path_ratio",
                                              "shortening_s", "wall_clearance_m", "body_clearance_m", "duration_s"};
  const auto fields = time_breakdown_fields();
  return std::find(added.begin(), added.end(), column) != added.end() ||
         std::any_of(fields.begin(), fields.end(),
                     [&](const TimeBreakdownField& field) { return column == field.column; });
}

}  // namespace

namespace {

std::string one_line(std::string text) {
  for (char& c : text)
    if (c == '\n' || c == '\r') c = ' ';
  return text;
}

/// Parsing helpers that name the file, line and column of a bad value.
class FieldReader {
 public:
  FieldReader(const CsvDocument& doc, std::string file) : doc_(doc), file_(std::move(file)) {}

  const std::string& text(std::size_t row, std::string_view column) const {
    return doc_.rows[row][csv_column(doc_, column, file_)];
  }
  template <typename Int>
  Int integer(std::size_t row, std::string_view column) const {
    const std::string& s = text(row, column);
    Int value{};
    const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), value);
    if (ec != std::errc() || end != s.data() + s.size() || s.empty()) throw bad(row, column, s);
    return value;
  }
  /// An empty cell, or a column the file does not have: no value.
  std::optional<double> optional_real(std::size_t row, std::string_view column) const {
    if (!csv_has_column(doc_, column) || text(row, column).empty()) return std::nullopt;
    return real(row, column);
  }
  double real(std::size_t row, std::string_view column) const {
    const std::string& s = text(row, column);
    char* end = nullptr;
    const double value = std::strtod(s.c_str(), &end);
    if (s.empty() || end != s.c_str() + s.size()) throw bad(row, column, s);
    return value;
  }
  InputError bad(std::size_t row, std::string_view column, const std::string& value) const {
    return InputError(file_, fmt::format("line {} {}", row + 2, column),
                      quote(value) + " is not a valid value");
  }

 private:
  const CsvDocument& doc_;
  std::string file_;
};

}  // namespace

namespace {

std::string optional_number(const std::optional<double>& value) {
  return value ? fmt::format("{:.4f}", *value) : "";
}

/// A clearance to the micrometre (sub-millimetre depths matter); none or +infinity: empty.
std::string clearance_text(const std::optional<double>& value) {
  return value && std::isfinite(*value) ? fmt::format("{:.6f}", *value) : "";
}

}  // namespace

std::vector<std::string> run_profile_texts(const std::optional<TimeBreakdown>& p) {
  std::vector<std::string> out;
  for (const TimeBreakdownField& field : time_breakdown_fields()) {
    if (!p) out.emplace_back();
    else if (field.clock) out.push_back(fmt::format("{:.6f}", (*p).*field.clock));
    else out.push_back(std::to_string((*p).*field.count));
  }
  return out;
}

std::string runs_csv_line(const RunRecord& r) {
  std::vector<std::string> fields{
      r.run.task, r.paper_name, r.category, r.run.planner, std::to_string(r.run.repeat),
      std::to_string(r.run.seed), std::string(to_string(r.status)), fmt::format("{:.6f}", r.time_s),
      fmt::format("{:.6f}", r.wall_s), r.pnp ? std::to_string(*r.pnp) : "",
      fmt::format("{:.1f}", r.peak_rss_mib), r.plan_file, one_line(r.reason),
      optional_number(r.agent_path_m), optional_number(r.object_path_m),
      optional_number(r.obstacle_path_m), optional_number(r.agent_path_bound_m),
      optional_number(r.agent_path_ratio),
      r.shortening_s ? fmt::format("{:.6f}", *r.shortening_s) : ""};
  for (auto& f : run_profile_texts(r.profile)) fields.push_back(std::move(f));
  fields.push_back(clearance_text(r.wall_clearance_m));
  fields.push_back(clearance_text(r.body_clearance_m));
  fields.push_back(optional_number(r.duration_s));
  return csv_line(fields);
}

RunsCsvContents read_runs_csv(const std::filesystem::path& path) {
  RunsCsvContents contents;
  if (!std::filesystem::exists(path)) return contents;
  const CsvDocument doc = read_csv_file(path);
  contents.dropped_truncated_row = doc.truncated_last_row;
  // The writers put the header first, atomically: a file without one, or with another, is not a
  // runs.csv, even when it has no rows to show it.
  if (doc.header.empty()) throw InputError(path.string(), "", "no header line (not a runs.csv)");
  for (const auto& column : runs_csv_columns())
    if (!optional_column(column)) csv_column(doc, column, path.string());
  const FieldReader field(doc, path.string());
  for (std::size_t row = 0; row < doc.rows.size(); ++row) {
    RunRecord r;
    r.run.task = field.text(row, "task");
    r.paper_name = field.text(row, "paper_name");
    r.category = field.text(row, "category");
    r.run.planner = field.text(row, "planner");
    r.run.repeat = field.integer<int>(row, "repeat");
    r.run.seed = field.integer<std::uint64_t>(row, "seed");
    const auto status = parse_run_status(field.text(row, "status"));
    if (!status) throw field.bad(row, "status", field.text(row, "status"));
    r.status = *status;
    r.time_s = field.real(row, "time_s");
    r.wall_s = field.real(row, "wall_s");
    if (!field.text(row, "pnp").empty()) r.pnp = field.integer<int>(row, "pnp");
    r.peak_rss_mib = field.real(row, "peak_rss_mib");
    r.plan_file = field.text(row, "plan_file");
    r.reason = field.text(row, "reason");
    r.agent_path_m = field.optional_real(row, "agent_path_m");
    r.object_path_m = field.optional_real(row, "object_path_m");
    r.obstacle_path_m = field.optional_real(row, "obstacle_path_m");
    r.agent_path_bound_m = field.optional_real(row, "agent_path_bound_m");
    r.agent_path_ratio = field.optional_real(row, "agent_path_ratio");
    r.shortening_s = field.optional_real(row, "shortening_s");
    r.wall_clearance_m = field.optional_real(row, "wall_clearance_m");
    r.body_clearance_m = field.optional_real(row, "body_clearance_m");
    r.duration_s = field.optional_real(row, "duration_s");
    // The profile's fields are written together: a run with the first has them all, except
    // those a folder written before they existed lacks (the refusal counters), which read as 0.
    if (field.optional_real(row, time_breakdown_fields().front().column)) {
      TimeBreakdown p;
      for (const TimeBreakdownField& column : time_breakdown_fields()) {
        if (!csv_has_column(doc, column.column)) continue;
        if (column.clock) p.*column.clock = field.real(row, column.column);
        else p.*column.count = field.integer<int>(row, column.column);
      }
      r.profile = p;
    }
    contents.records.push_back(std::move(r));
  }
  return contents;
}

void write_runs_csv(const std::filesystem::path& path, const std::vector<RunRecord>& records) {
  std::string text = csv_line(runs_csv_columns());
  for (const auto& r : records) text += runs_csv_line(r);
  write_file_atomically(path, text);
}

RunsCsvWriter::RunsCsvWriter(const std::filesystem::path& path) : path_(path) {
  const bool fresh = !std::filesystem::exists(path) || std::filesystem::file_size(path) == 0;
  file_ = std::fopen(path.c_str(), "a");
  if (!file_) throw InputError(path.string(), "", "cannot open for writing");
  if (fresh) {
    const std::string header = csv_line(runs_csv_columns());
    std::fputs(header.c_str(), file_);
    std::fflush(file_);
  }
}

RunsCsvWriter::~RunsCsvWriter() {
  if (file_) std::fclose(file_);
}

void RunsCsvWriter::write(const RunRecord& record) {
  const std::string line = runs_csv_line(record);
  if (std::fputs(line.c_str(), file_) < 0 || std::fflush(file_) != 0)
    throw InputError(path_.string(), "", "cannot append a row");
}

}  // namespace segman::benchmark
