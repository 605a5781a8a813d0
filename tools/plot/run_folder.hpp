// A benchmark run folder as the pictures see it (the layout segman_bench --all writes):
//   manifest.json  {"tasks": [{"task": "corner", "scene_file": "/abs/scenes/corner.json"}, ...]}
//   runs.csv       one row per run (result_files.hpp), plan_file relative to the folder
//   table.csv      the Table I layout
//   plans/*.json   the plans
// Only the manifest's "tasks" array is read. Without a manifest (or when a scene_file it names
// no longer exists, e.g. a folder committed from another machine) a task's scene is
// `scenes_dir`/<task>.json.
#pragma once

#include "manipulation_plan/plan.hpp"
#include "plot/result_files.hpp"
#include "scene/scene.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace segman::plot {

struct RunTask {
  std::string task;
  std::filesystem::path scene_file;
};

class RunFolder {
 public:
  /// Reads the manifest (if any) and runs.csv (if any). A folder with neither, or a path that is
  /// not a folder, is an InputError naming it.
  static RunFolder open(const std::filesystem::path& dir, const std::filesystem::path& scenes_dir);

  const std::filesystem::path& dir() const { return dir_; }
  /// In the manifest's order, then tasks only runs.csv names, in order of appearance.
  const std::vector<RunTask>& tasks() const { return tasks_; }
  const std::vector<RunRow>& runs() const { return runs_; }
  std::filesystem::path table_csv() const { return dir_ / "table.csv"; }

  /// The first solved run of `task` with a plan file, in runs.csv order; planner "" accepts any
  /// planner. nullptr when there is none.
  const RunRow* first_solved(const std::string& task, const std::string& planner = "") const;
  /// Counts of runs and solved runs of `task` (and `planner`, "" for all).
  std::pair<int, int> solved_count(const std::string& task, const std::string& planner = "") const;

  Scene load_scene(const RunTask& task) const;
  Plan load_plan(const RunRow& run) const;

 private:
  std::filesystem::path dir_;
  std::vector<RunTask> tasks_;
  std::vector<RunRow> runs_;
};

}  // namespace segman::plot
