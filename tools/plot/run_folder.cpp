#include "plot/run_folder.hpp"

#include "manipulation_plan/plan_json.hpp"
#include "scene/input_error.hpp"
#include "scene/input_file.hpp"
#include "scene/scene_json.hpp"

#include <algorithm>

namespace segman::plot {

namespace fs = std::filesystem;

RunFolder RunFolder::open(const fs::path& dir, const fs::path& scenes_dir) {
  RunFolder folder;
  folder.dir_ = dir;
  const fs::path manifest = dir / "manifest.json";
  const fs::path runs = dir / "runs.csv";
  if (!fs::is_directory(dir) || (!fs::exists(manifest) && !fs::exists(runs)))
    throw InputError(dir.string(), "", "not a run folder (no manifest.json or runs.csv)");

  const auto add_task = [&](const std::string& task, fs::path scene_file) {
    const auto same = [&task](const RunTask& t) { return t.task == task; };
    if (std::any_of(folder.tasks_.begin(), folder.tasks_.end(), same)) return;
    if (!scene_file.empty()) scene_file = locate_moved_file(scene_file, dir);
    if (scene_file.empty() || !fs::is_regular_file(scene_file))
      scene_file = scenes_dir / (task + ".json");
    folder.tasks_.push_back({task, std::move(scene_file)});
  };
  if (fs::exists(manifest)) {
    const nlohmann::json j = read_json_file(manifest);
    if (j.contains("tasks")) {
      if (!j["tasks"].is_array()) throw InputError(manifest.string(), "tasks", "not an array");
      for (std::size_t i = 0; i < j["tasks"].size(); ++i) {
        const auto& t = j["tasks"][i];
        const std::string field = "tasks[" + std::to_string(i) + "]";
        if (!t.is_object() || !t.contains("task") || !t["task"].is_string())
          throw InputError(manifest.string(), field + ".task", "missing or not a string");
        const bool has_file = t.contains("scene_file") && t["scene_file"].is_string();
        add_task(t["task"].get<std::string>(),
                 has_file ? fs::path(t["scene_file"].get<std::string>()) : fs::path());
      }
    }
  }
  folder.runs_ = read_runs(runs);
  for (const RunRow& run : folder.runs_) add_task(run.task, {});
  return folder;
}

const RunRow* RunFolder::first_solved(const std::string& task, const std::string& planner) const {
  for (const RunRow& run : runs_)
    if (run.task == task && run.solved() && !run.plan_file.empty() &&
        (planner.empty() || run.planner == planner))
      return &run;
  return nullptr;
}

std::pair<int, int> RunFolder::solved_count(const std::string& task,
                                            const std::string& planner) const {
  int runs = 0, solved = 0;
  for (const RunRow& run : runs_)
    if (run.task == task && (planner.empty() || run.planner == planner)) {
      ++runs;
      solved += run.solved() ? 1 : 0;
    }
  return {runs, solved};
}

Scene RunFolder::load_scene(const RunTask& task) const { return segman::load_scene(task.scene_file); }

Plan RunFolder::load_plan(const RunRow& run) const { return segman::load_plan(dir_ / run.plan_file); }

}  // namespace segman::plot
