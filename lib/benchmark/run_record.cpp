#include "benchmark/run_record.hpp"

#include "benchmark/csv.hpp"
#include "scene/input_error.hpp"

#include <fmt/format.h>

#include <charconv>
#include <cstdlib>

namespace segman::benchmark {

const std::vector<std::string>& runs_csv_columns() {
  static const std::vector<std::string> columns{
      "task",   "paper_name", "category",     "planner",   "repeat", "seed", "status",
      "time_s", "wall_s",     "pnp",          "peak_rss_mib", "plan_file", "reason"};
  return columns;
}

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

std::string runs_csv_line(const RunRecord& r) {
  return csv_line({r.run.task, r.paper_name, r.category, r.run.planner,
                   std::to_string(r.run.repeat), std::to_string(r.run.seed),
                   std::string(to_string(r.status)), fmt::format("{:.6f}", r.time_s),
                   fmt::format("{:.6f}", r.wall_s), r.pnp ? std::to_string(*r.pnp) : "",
                   fmt::format("{:.1f}", r.peak_rss_mib), r.plan_file, one_line(r.reason)});
}

RunsCsvContents read_runs_csv(const std::filesystem::path& path) {
  RunsCsvContents contents;
  if (!std::filesystem::exists(path)) return contents;
  const CsvDocument doc = read_csv_file(path);
  contents.dropped_truncated_row = doc.truncated_last_row;
  // The writers put the header first, atomically: a file without one, or with another, is not a
  // runs.csv, even when it has no rows to show it.
  if (doc.header.empty()) throw InputError(path.string(), "", "no header line (not a runs.csv)");
  for (const auto& column : runs_csv_columns()) csv_column(doc, column, path.string());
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
