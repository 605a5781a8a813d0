#include "scene/task_index.hpp"

#include "scene/input_error.hpp"
#include "scene/input_file.hpp"

#include <set>

namespace segman {

TaskIndex load_task_index(const std::filesystem::path& path) {
  const std::string file = path.string();
  const nlohmann::json j = read_json_file(path);
  if (!j.is_object()) throw InputError(file, "(document)", "expected an object");
  TaskIndex index;
  if (const auto about = j.find("about"); about != j.end()) {
    if (!about->is_string()) throw InputError(file, "about", "expected a string");
    index.about = about->get<std::string>();
  }
  const auto tasks = j.find("tasks");
  if (tasks == j.end() || !tasks->is_array()) throw InputError(file, "tasks", "missing or not an array");
  std::set<std::string> seen;
  for (std::size_t i = 0; i < tasks->size(); ++i) {
    const std::string field = "tasks[" + std::to_string(i) + "]";
    const nlohmann::json& t = (*tasks)[i];
    if (!t.is_string()) throw InputError(file, field, "expected a string");
    const std::string name = t.get<std::string>();
    // A plain file name: the scene is <name>.json beside the index, never elsewhere.
    if (name.empty() || name.size() > 200 || name == "." || name == ".." ||
        name.find_first_of("/\\\n\r\t") != std::string::npos || name.front() == '-')
      throw InputError(file, field, "not a plain scene name");
    if (!seen.insert(name).second) throw InputError(file, field, quote(name) + " is listed twice");
    index.tasks.push_back(name);
  }
  return index;
}

void save_task_index(const TaskIndex& index, const std::filesystem::path& path) {
  std::string text = "{\n  \"about\": " + nlohmann::json(index.about).dump() + ",\n  \"tasks\": [";
  for (std::size_t i = 0; i < index.tasks.size(); ++i)
    text += (i ? ",\n    " : "\n    ") + nlohmann::json(index.tasks[i]).dump();
  text += index.tasks.empty() ? "]\n}\n" : "\n  ]\n}\n";
  write_text_file(path, text);
}

}  // namespace segman
