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
  // The parser itself is iterative; the depth is checked as each array or object opens, so a
  // hostile document never reaches code that recurses over it.
  struct TooDeep {};
  const auto depth_limit = [&limits](int depth, nlohmann::json::parse_event_t event,
                                     nlohmann::json&) {
    const bool opens = event == nlohmann::json::parse_event_t::object_start ||
                       event == nlohmann::json::parse_event_t::array_start;
    if (opens && depth >= limits.max_json_depth) throw TooDeep{};
    return true;
  };
  try {
    return nlohmann::json::parse(text, depth_limit);
  } catch (const TooDeep&) {
    throw InputError(file, "",
                     "arrays and objects nested more than " +
                         std::to_string(limits.max_json_depth) +
                         " levels deep (SceneLimits::max_json_depth)");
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
