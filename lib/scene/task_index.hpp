// A task index: the JSON file that lists the scenes of a catalogue in order. scenes/index.json
// lists the 15 tasks of Table I; `segman_bench generate` writes one beside every generated suite.
//   {"about": "...", "tasks": ["maze-easy", "maze", ...]}
// Each name is a scene file <name>.json in the index's folder.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace segman {

struct TaskIndex {
  std::string about;               ///< one sentence on what the catalogue is
  std::vector<std::string> tasks;  ///< scene names, in order
};

/// Reads an index; InputError naming the file and the field on anything malformed (not JSON, no
/// `tasks` array, a name that is not a plain file name, a name listed twice).
TaskIndex load_task_index(const std::filesystem::path& path);

/// Writes `index` (two-space JSON, one name per line).
void save_task_index(const TaskIndex& index, const std::filesystem::path& path);

}  // namespace segman
