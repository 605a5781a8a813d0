#include "benchmark/csv.hpp"

#include "scene/input_error.hpp"

#include <fstream>
#include <sstream>
#include <system_error>

namespace segman::benchmark {

std::string csv_field(std::string_view field) {
  if (field.find_first_of(",\"\r\n") == std::string_view::npos) return std::string(field);
  std::string quoted = "\"";
  for (const char c : field) {
    if (c == '"') quoted += '"';
    quoted += c;
  }
  return quoted + '"';
}

std::string csv_line(const std::vector<std::string>& fields) {
  std::string line;
  for (std::size_t i = 0; i < fields.size(); ++i) {
    if (i > 0) line += ',';
    line += csv_field(fields[i]);
  }
  return line + '\n';
}

CsvDocument parse_csv(std::string_view text, const std::string& file, UnterminatedRow last_row) {
  CsvDocument doc;
  std::vector<std::vector<std::string>> records;
  std::vector<std::string> record;
  std::string field;
  bool quoted = false, field_started = false;
  const auto end_record = [&] {
    record.push_back(std::move(field));
    field.clear();
    field_started = false;
    const bool blank = record.size() == 1 && record[0].empty();
    if (!blank) records.push_back(std::move(record));
    record.clear();
  };
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (quoted) {
      if (c == '"' && i + 1 < text.size() && text[i + 1] == '"') {
        field += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        field += c;
      }
    } else if (c == '"' && !field_started) {
      quoted = field_started = true;
    } else if (c == ',') {
      record.push_back(std::move(field));
      field.clear();
      field_started = false;
    } else if (c == '\n') {
      if (!field.empty() && field.back() == '\r') field.pop_back();
      end_record();
    } else {
      field += c;
      field_started = true;
    }
  }
  const bool unterminated = quoted || field_started || !record.empty();
  doc.truncated_last_row = unterminated;
  if (unterminated && !quoted && last_row == UnterminatedRow::KeepIfComplete) {
    end_record();
    if (records.size() >= 2 && records.back().size() == records.front().size()) {
      doc.truncated_last_row = false;
    } else if (records.size() >= 2) {
      records.pop_back();
    }
  }
  if (records.empty()) return doc;
  doc.header = std::move(records.front());
  for (std::size_t r = 1; r < records.size(); ++r) {
    if (records[r].size() != doc.header.size())
      throw InputError(file, "line " + std::to_string(r + 1),
                       std::to_string(records[r].size()) + " fields, the header has " +
                           std::to_string(doc.header.size()));
    doc.rows.push_back(std::move(records[r]));
  }
  return doc;
}

CsvDocument read_csv_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path.string(), "", "cannot open");
  std::ostringstream text;
  text << in.rdbuf();
  return parse_csv(text.str(), path.string());
}

std::size_t csv_column(const CsvDocument& doc, std::string_view name, const std::string& file) {
  for (std::size_t i = 0; i < doc.header.size(); ++i)
    if (doc.header[i] == name) return i;
  throw InputError(file, std::string(name), "missing column");
}

bool csv_has_column(const CsvDocument& doc, std::string_view name) {
  for (const auto& column : doc.header)
    if (column == name) return true;
  return false;
}

void write_file_atomically(const std::filesystem::path& path, std::string_view text) {
  const std::filesystem::path temporary = path.string() + ".tmp";
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    out.write(text.data(), static_cast<std::streamsize>(text.size()));
    out.flush();
    if (!out) throw InputError(temporary.string(), "", "cannot write");
  }
  std::error_code ec;
  std::filesystem::rename(temporary, path, ec);
  if (ec) throw InputError(path.string(), "", "cannot replace: " + ec.message());
}

}  // namespace segman::benchmark
