// Resolving `--scene NAME_OR_FILE` and the task catalogue (scenes/index.json).
#include "commands.hpp"
#include "scene/input_error.hpp"
#include "scene/task_index.hpp"

#include <fmt/format.h>

#include <cstdlib>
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

Catalogue load_catalogue(const std::string& suite) {
  if (suite.empty()) return {scenes_directory(), task_names()};
  const fs::path given(suite);
  const fs::path index = fs::is_directory(given) ? given / "index.json" : given;
  if (!fs::is_regular_file(index))
    throw InputError(suite, "", "not a suite (no index.json; make one with segman_bench generate)");
  return {index.parent_path(), load_task_index(index).tasks};
}

std::vector<std::string> task_names() {
  return load_task_index(scenes_directory() / "index.json").tasks;
}

fs::path resolve_scene(const std::string& name_or_file, const std::string& option,
                       const Catalogue* catalogue) {
  const fs::path as_path(name_or_file);
  if (fs::is_regular_file(as_path)) return as_path;
  if (as_path.extension() == ".json" || name_or_file.find('/') != std::string::npos)
    throw InputError(name_or_file, "", "no such scene file");
  const fs::path dir = catalogue ? catalogue->dir : scenes_directory();
  const fs::path in_catalogue = dir / (name_or_file + ".json");
  if (fs::is_regular_file(in_catalogue)) return in_catalogue;
  const std::vector<std::string> names = catalogue ? catalogue->tasks : task_names();
  std::string known;
  for (std::size_t i = 0; i < names.size() && i < 20; ++i) known += (i ? ", " : "") + names[i];
  if (names.size() > 20) known += fmt::format(", ... ({} in all)", names.size());
  throw InputError(option, "", "unknown task " + quote(name_or_file) + " (known: " + known + ")");
}

}  // namespace segman::app
