#include "generator/suite.hpp"

#include "generator/families.hpp"
#include "manipulation_plan/plan_json.hpp"
#include "scene/input_error.hpp"
#include "scene/scene_json.hpp"
#include "scene/task_index.hpp"

#include <fmt/format.h>

#include <algorithm>

namespace segman::generator {

namespace fs = std::filesystem;

fs::path witness_file(const fs::path& dir, const std::string& task) { return dir / kWitnessFolder / (task + ".json"); }

SuiteOutcome write_suite(const fs::path& dir, const GenerationParameters& p,
                         const std::function<void(int, const std::string&)>& progress) {
  const fs::path index_file = dir / "index.json";
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec || !fs::is_directory(dir)) throw InputError(dir.string(), "", "cannot create the suite folder");
  TaskIndex index;
  if (fs::exists(index_file)) index = load_task_index(index_file);
  if (index.about.empty())
    index.about = "Procedurally generated scenes (segman_bench generate); each scene's `generator` "
                  "record says how it was made. Run with: segman_bench --suite <this folder>.";
  const std::string prefix = p.name_prefix.empty() ? family_name(p.family) : p.name_prefix;
  for (int i = 0; i < p.count; ++i) {
    const std::string task = fmt::format("{}-{:03d}", prefix, i);
    if (std::find(index.tasks.begin(), index.tasks.end(), task) != index.tasks.end() ||
        fs::exists(dir / (task + ".json")))
      throw InputError(dir.string(), task,
                       "a scene of that name is already there (choose another --prefix or --out)");
  }
  SuiteOutcome outcome;
  for (int i = 0; i < p.count; ++i) {
    std::string why;
    const std::optional<GeneratedScene> made = generate_scene(p, i, &why);
    if (!made) {
      outcome.failed_index = i;
      outcome.why = why;
      break;
    }
    save_scene(made->scene, dir / (made->scene.task + ".json"));
    if (made->witness) {
      fs::create_directories(dir / kWitnessFolder);
      save_plan(*made->witness, witness_file(dir, made->scene.task));
    }
    index.tasks.push_back(made->scene.task);
    save_task_index(index, index_file);
    outcome.written.push_back(made->scene.task);
    if (progress) progress(i, made->scene.task);
  }
  return outcome;
}

}  // namespace segman::generator
