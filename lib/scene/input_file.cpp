#include "scene/input_file.hpp"

#include "scene/input_error.hpp"

#include <fstream>
#include <sstream>
#include <vector>

namespace segman {
namespace {

/// nlohmann's messages start with "[json.exception.parse_error.101] "; the user needs the rest.
std::string strip_exception_id(const std::string& what) {
  const auto close = what.find("] ");
  return what.rfind("[json.exception.", 0) == 0 && close != std::string::npos
             ? what.substr(close + 2)
             : what;
}

/// The first pass over a document: no values are kept, only how deep arrays and objects nest,
/// and the first syntax error. (nlohmann's DOM parser with a callback, the obvious place for a
/// depth limit, searches the enclosing container for a discarded value each time an object
/// closes: quadratic in the length of an array of objects, such as a plan's segments. The plain
/// DOM parser of the second pass is linear, and iterative like this one.)
class DepthCheck final : public nlohmann::json_sax<nlohmann::json> {
 public:
  explicit DepthCheck(int max_depth) : max_depth_(max_depth) {}

  bool too_deep() const { return too_deep_; }
  const std::string& error() const { return error_; }

  bool null() override { return true; }
  bool boolean(bool) override { return true; }
  bool number_integer(number_integer_t) override { return true; }
  bool number_unsigned(number_unsigned_t) override { return true; }
  bool number_float(number_float_t, const string_t&) override { return true; }
  bool string(string_t&) override { return true; }
  bool binary(binary_t&) override { return true; }
  bool key(string_t&) override { return true; }
  bool start_object(std::size_t) override { return open(); }
  bool end_object() override { return close(); }
  bool start_array(std::size_t) override { return open(); }
  bool end_array() override { return close(); }
  bool parse_error(std::size_t, const std::string&, const nlohmann::detail::exception& e) override {
    error_ = e.what();
    return false;
  }

 private:
  bool open() {
    if (depth_ >= max_depth_) {
      too_deep_ = true;
      return false;
    }
    ++depth_;
    return true;
  }
  bool close() {
    --depth_;
    return true;
  }

  int max_depth_;
  int depth_ = 0;
  bool too_deep_ = false;
  std::string error_;
};

}  // namespace

std::string read_text_file(const std::filesystem::path& path, const SceneLimits& limits) {
  const std::string file = path.string();
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
    throw InputError(file, "", std::filesystem::exists(path, ec) ? "not a regular file"
                                                                 : "no such file");
  const auto bytes = std::filesystem::file_size(path, ec);
  if (!ec && bytes > limits.max_input_bytes)
    throw InputError(file, "",
                     std::to_string(bytes) + " bytes, more than the " +
                         std::to_string(limits.max_input_bytes) +
                         " an input file may have (SceneLimits::max_input_bytes)");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(file, "", "cannot open file");
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

nlohmann::json parse_json_text(std::string_view text, const std::string& file,
                               const SceneLimits& limits) {
  // The depth is checked as each array or object opens, in a pass of its own, so a hostile
  // document never reaches code that recurses over it.
  DepthCheck check(limits.max_json_depth);
  if (!nlohmann::json::sax_parse(text, &check)) {
    if (check.too_deep())
      throw InputError(file, "",
                       "arrays and objects nested more than " +
                           std::to_string(limits.max_json_depth) +
                           " levels deep (SceneLimits::max_json_depth)");
    throw InputError(file, "", "not valid JSON: " + strip_exception_id(check.error()));
  }
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {
    throw InputError(file, "", "not valid JSON: " + strip_exception_id(e.what()));
  }
}

nlohmann::json read_json_file(const std::filesystem::path& path, const SceneLimits& limits) {
  return parse_json_text(read_text_file(path, limits), path.string(), limits);
}

void write_text_file(const std::filesystem::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) throw InputError(path.string(), "", "cannot open for writing");
  out << text;
  out.close();
  if (!out) throw InputError(path.string(), "", "write failed");
}

std::filesystem::path locate_moved_file(const std::filesystem::path& recorded,
                                        const std::filesystem::path& near) {
  namespace fs = std::filesystem;
  std::error_code error;  // of the absolute path only: a missing candidate is no error
  std::error_code ignored;
  if (fs::is_regular_file(recorded, ignored)) return recorded;
  const fs::path relative = recorded.relative_path();
  const std::vector<fs::path> parts(relative.begin(), relative.end());
  // A run folder sits a few levels below the clone it was made in (results/NAME): the longest
  // trailing part of the recorded path is looked for under `near` and the folders above it,
  // nearest first, then the next longest.
  constexpr int kLevelsUp = 4;
  constexpr std::size_t kShortestTail = 2;  // a folder and the file name
  std::vector<fs::path> bases{fs::absolute(near, error)};
  while (!error && bases.size() <= kLevelsUp && bases.back() != bases.back().parent_path())
    bases.push_back(bases.back().parent_path());
  for (std::size_t first = 0; !error && first + kShortestTail <= parts.size(); ++first) {
    for (const fs::path& base : bases) {
      fs::path candidate = base;
      for (std::size_t i = first; i < parts.size(); ++i) candidate /= parts[i];
      if (fs::is_regular_file(candidate, ignored)) return candidate;
    }
  }
  return recorded;
}

}  // namespace segman
