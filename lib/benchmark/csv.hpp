// Minimal RFC 4180 CSV: what runs.csv and table.csv need, no more. The one CSV reader of the
// project: the benchmark resumes from its files, the plot tool draws them.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace segman::benchmark {

/// `field` quoted when it holds a comma, a quote or a line break (quotes doubled).
std::string csv_field(std::string_view field);
/// The fields joined by commas, each through csv_field, ending with '\n'.
std::string csv_line(const std::vector<std::string>& fields);

struct CsvDocument {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  /// True when the text ended inside a row (no final line break): the writer was killed while
  /// writing it. That row is not in `rows`.
  bool truncated_last_row = false;
};

/// What to do with a last row that has no line break after it.
enum class UnterminatedRow {
  Drop,            ///< always dropped (truncated_last_row): the benchmark's own files end rows
                   ///< with '\n', so a row without one was being written when the writer died
  KeepIfComplete,  ///< kept when it has the header's field count (a hand-written file), else
                   ///< dropped (truncated_last_row)
};

/// Parses `text`; `file` names the source in errors. A row whose field count differs from the
/// header's is an InputError(file, "line N", ...). Blank lines are skipped.
CsvDocument parse_csv(std::string_view text, const std::string& file,
                      UnterminatedRow last_row = UnterminatedRow::Drop);
/// Reads and parses `path`; InputError when it cannot be read.
CsvDocument read_csv_file(const std::filesystem::path& path);

/// Column index of `name` in `doc.header`; InputError(file, name, "missing column") if absent.
std::size_t csv_column(const CsvDocument& doc, std::string_view name, const std::string& file);
/// Whether `doc.header` has the column `name`.
bool csv_has_column(const CsvDocument& doc, std::string_view name);

/// Writes `text` to `path` atomically (a temporary file in the same folder, then rename), so a
/// reader or a crash never sees half a file. InputError when the folder is not writable.
void write_file_atomically(const std::filesystem::path& path, std::string_view text);

}  // namespace segman::benchmark
