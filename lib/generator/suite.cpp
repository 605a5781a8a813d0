#include "generator/suite.hpp"

#include "generator/families.hpp"
#include "manipulation_plan/plan_json.hpp"
#include "scene/input_error.hpp"
#include "scene/scene_json.hpp"
#include "scene/task_index.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <condition_variable>
#include <mutex>
#include <optional>
#include <thread>

namespace segman::generator {

namespace fs = std::filesystem;

fs::path witness_file(const fs::path& dir, const std::string& task) { return dir / kWitnessFolder / (task + ".json"); }

SuiteOutcome write_suite(const fs::path& dir, const GenerationParameters& p,
                         const std::function<void(int, const std::string&)>& progress, int jobs_wanted) {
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
  // Scene i is a function of p and i alone, so `jobs` workers make scenes in any order and they
  // are written in index order; after a scene that cannot be certified no further one is taken.
  const int jobs = std::max(1, std::min(jobs_wanted, p.count));
  std::vector<std::optional<GeneratedScene>> made(static_cast<std::size_t>(p.count));
  std::vector<std::string> whys(made.size());
  std::vector<char> done(made.size(), 0);
  std::mutex mutex;
  std::condition_variable finished;
  int next = 0;
  bool stop = false;
  const auto work = [&] {
    for (;;) {
      int i = 0;
      {
        const std::lock_guard<std::mutex> lock(mutex);
        if (stop || next >= p.count) return;
        i = next++;
      }
      std::string why;
      std::optional<GeneratedScene> scene = generate_scene(p, i, &why);
      const std::lock_guard<std::mutex> lock(mutex);
      if (!scene) stop = true;
      made[static_cast<std::size_t>(i)] = std::move(scene);
      whys[static_cast<std::size_t>(i)] = std::move(why);
      done[static_cast<std::size_t>(i)] = 1;
      finished.notify_all();
    }
  };
  // `jobs` workers make the scenes; this thread writes each as soon as it and those before it
  // are made (so a stopped run keeps what it made).
  std::vector<std::thread> workers;
  for (int w = 0; w < jobs; ++w) workers.emplace_back(work);
  for (int i = 0; i < p.count; ++i) {
    std::unique_lock<std::mutex> lock(mutex);
    finished.wait(lock, [&] { return done[static_cast<std::size_t>(i)] != 0; });
    std::optional<GeneratedScene> scene = std::move(made[static_cast<std::size_t>(i)]);
    lock.unlock();
    if (!scene) {
      outcome.failed_index = i;
      outcome.why = whys[static_cast<std::size_t>(i)];
      break;
    }
    save_scene(scene->scene, dir / (scene->scene.task + ".json"));
    if (scene->witness) {
      fs::create_directories(dir / kWitnessFolder);
      save_plan(*scene->witness, witness_file(dir, scene->scene.task));
    }
    index.tasks.push_back(scene->scene.task);
    save_task_index(index, index_file);
    outcome.written.push_back(scene->scene.task);
    if (progress) progress(i, scene->scene.task);
  }
  {
    const std::lock_guard<std::mutex> lock(mutex);
    stop = true;
  }
  for (std::thread& worker : workers) worker.join();
  return outcome;
}

}  // namespace segman::generator
