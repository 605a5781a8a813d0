// Resolving `--scene NAME_OR_FILE` and the task catalogue (scenes/index.json).
#include "commands.hpp"
#include "scene/input_error.hpp"

#include <nlohmann/json.hpp>

#include <cstdlib>
#include <fstream>
#include <unistd.h>

namespace segman::app {

namespace fs = std::filesystem;

fs::path scenes_directory() {
  if (const char* env = std::getenv("SEGMAN_SCENES_DIR"); env && *env) return env;
  // The binary lives in build/, the scenes beside build/ in the clone.
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    const fs::path beside = exe.parent_path().parent_path() / "scenes";
    if (fs::is_regular_file(beside / "index.json")) return beside;
  }
  return SEGMAN_SCENES_DIR;
}

std::vector<std::string> task_names() {
  const fs::path index = scenes_directory() / "index.json";
  std::ifstream in(index);
  if (!in) throw InputError(index.string(), "", "cannot open the task index");
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    throw InputError(index.string(), "", "not valid JSON");
  }
  if (!j.contains("tasks") || !j["tasks"].is_array())
    throw InputError(index.string(), "tasks", "missing or not an array");
  std::vector<std::string> names;
  for (const auto& t : j["tasks"]) {
    if (!t.is_string()) throw InputError(index.string(), "tasks", "entries must be strings");
    names.push_back(t.get<std::string>());
  }
  return names;
}

fs::path resolve_scene(const std::string& name_or_file, const std::string& option) {
  const fs::path as_path(name_or_file);
  if (fs::is_regular_file(as_path)) return as_path;
  if (as_path.extension() == ".json" || name_or_file.find('/') != std::string::npos)
    throw InputError(name_or_file, "", "no such scene file");
  const fs::path in_catalogue = scenes_directory() / (name_or_file + ".json");
  if (fs::is_regular_file(in_catalogue)) return in_catalogue;
  std::string known;
  for (const auto& t : task_names()) known += (known.empty() ? "" : ", ") + t;
  throw InputError(option, "", "unknown task " + quote(name_or_file) + " (known: " + known + ")");
}

}  // namespace segman::app
