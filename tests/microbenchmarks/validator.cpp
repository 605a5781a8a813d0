// Benchmark of the plan validator: every plan of the given run folders (default: the committed
// results/*/) validated against its task scene, in process, `--repeats` times; prints the verdicts
// counted, the validation time per plan and the points the motion check probed.
//
//   build/bench_validator [--repeats N] [RUN_FOLDER ...]
//
// Wall time on a shared machine: compare builds interleaved, on the same plans.
#include "manipulation_plan/plan_json.hpp"
#include "manipulation_plan/validator.hpp"
#include "scene/scene_json.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

using namespace segman;
namespace fs = std::filesystem;

int main(int argc, char** argv) {
  const fs::path source = fs::path(__FILE__).parent_path() / "../..";
  int repeats = 1;
  std::vector<fs::path> folders;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--repeats" && i + 1 < argc) {
      repeats = std::stoi(argv[++i]);
    } else {
      folders.emplace_back(arg);
    }
  }
  if (folders.empty())
    for (const auto& entry : fs::directory_iterator(source / "results"))
      if (fs::is_directory(entry.path() / "plans")) folders.push_back(entry.path());
  std::sort(folders.begin(), folders.end());

  std::map<std::string, Scene> scenes;
  std::vector<std::pair<const Scene*, Plan>> plans;
  for (const fs::path& folder : folders)
    for (const auto& entry : fs::directory_iterator(folder / "plans")) {
      Plan plan = load_plan(entry.path());
      auto it = scenes.find(plan.task);
      if (it == scenes.end())
        it = scenes.emplace(plan.task, load_scene(source / "scenes" / (plan.task + ".json"))).first;
      plans.emplace_back(&it->second, std::move(plan));
    }

  int valid = 0;
  std::int64_t checked = 0, refined = 0;
  const auto start = std::chrono::steady_clock::now();
  for (int r = 0; r < repeats; ++r)
    for (const auto& [scene, plan] : plans) {
      const ValidationResult result = validate_plan(*scene, plan);
      if (r == 0) {
        valid += result.valid;
        checked += result.points_checked;
        refined += result.points_refined;
      }
    }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf("%zu plans, %d valid; %.3f ms per plan (%d repeats, %.2f s); %lld points checked, %lld of them "
              "refined (%.2f%%)\n",
              plans.size(), valid, 1e3 * seconds / (repeats * static_cast<double>(plans.size())), repeats, seconds,
              static_cast<long long>(checked), static_cast<long long>(refined),
              checked ? 100.0 * static_cast<double>(refined) / static_cast<double>(checked) : 0.0);
  return valid == static_cast<int>(plans.size()) ? 0 : 1;
}
