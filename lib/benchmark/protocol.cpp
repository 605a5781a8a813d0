#include "benchmark/protocol.hpp"

#include "benchmark/csv.hpp"
#include "benchmark/ompl_log.hpp"
#include "benchmark/suite_summary.hpp"
#include "benchmark/table.hpp"
#include "scene/scene_json.hpp"
#include "scene/input_error.hpp"
#include "world/scene_check.hpp"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <unistd.h>

#include <algorithm>
#include <fstream>
#include <map>
#include <set>
#include <utility>

namespace segman::benchmark {

namespace fs = std::filesystem;

namespace {

constexpr const char* kManifest = "manifest.json";
constexpr const char* kRuns = "runs.csv";

/// What the protocol reads from a folder's manifest.json (read once): the task and planner
/// orders, the protocol's for a run folder, "task_order"/"planner_order" for a merged one, and
/// the scene file of every task (a merged folder's from the folders it was merged from, where
/// they are still there). Empty without a manifest.
struct FolderManifest {
  std::vector<std::string> tasks;
  std::vector<std::string> planners;
  std::map<std::string, fs::path> scene_files;
};

FolderManifest read_folder_manifest(const fs::path& dir, int depth = 0) {
  const fs::path path = dir / kManifest;
  FolderManifest folder;
  if (!fs::is_regular_file(path)) return folder;
  std::ifstream in(path);
  auto json = nlohmann::ordered_json::parse(in, nullptr, /*allow_exceptions=*/false);
  if (!json.is_object() || !json.contains("merged_from")) {
    const Manifest manifest = Manifest::from_json(std::move(json), path);
    folder.tasks = manifest.protocol().task_names();
    folder.planners = manifest.protocol().planner_names();
    for (const auto& task : manifest.protocol().tasks)
      folder.scene_files.emplace(task.task, task.scene_file);
    return folder;
  }
  try {
    folder.tasks = json.at("task_order").get<std::vector<std::string>>();
    folder.planners = json.at("planner_order").get<std::vector<std::string>>();
  } catch (const nlohmann::json::exception& e) {
    throw InputError(path.string(), "", std::string("malformed merged manifest: ") + e.what());
  }
  // The scene files are a convenience (the suite summary): a source folder that is gone or
  // unreadable leaves them out, and a merge of merges is followed one level only.
  if (depth > 0 || !json["merged_from"].is_array()) return folder;
  for (const auto& source : json["merged_from"]) {
    if (!source.is_object() || !source.contains("folder") || !source["folder"].is_string()) continue;
    try {
      const fs::path recorded = source["folder"].get<std::string>();
      const FolderManifest from =
          read_folder_manifest(recorded.is_relative() ? dir / recorded : recorded, depth + 1);
      folder.scene_files.insert(from.scene_files.begin(), from.scene_files.end());
    } catch (const InputError& e) {
      spdlog::warn("suite summary: {}", e.what());
    }
  }
  return folder;
}

/// The generated scenes among `files` (a scene that is gone or unreadable is left out).
std::map<std::string, SuiteTask> suite_tasks(const std::map<std::string, fs::path>& files) {
  std::map<std::string, SuiteTask> tasks;
  for (const auto& [task, file] : files) {
    try {
      const Scene scene = load_scene(file);
      if (scene.generator) {
        const auto& knobs = scene.generator->parameters;
        const auto cells = knobs.find("cells");
        tasks[task] = SuiteTask{scene.generator->family,
                                static_cast<int>(scene.movable_obstacles.size()),
                                cells == knobs.end() ? 0 : static_cast<int>(cells->second),
                                static_cast<int>(scene.object_goals().size())};
      }
    } catch (const InputError& e) {
      spdlog::warn("suite summary: {}", e.what());
    }
  }
  return tasks;
}

/// Appends to `order` the items of `more` it does not hold yet.
void extend_order(std::vector<std::string>& order, const std::vector<std::string>& more) {
  for (const auto& item : more)
    if (std::find(order.begin(), order.end(), item) == order.end()) order.push_back(item);
}

int count_solved(const std::vector<RunRecord>& records) {
  return static_cast<int>(std::count_if(records.begin(), records.end(), [](const RunRecord& r) {
    return r.status == RunStatus::Solved;
  }));
}

/// Runs `pending` into `run_dir`, appending to runs.csv, and rebuilds the tables after, also
/// when interrupted (the finished rows are results).
ProtocolOutcome run_session(const fs::path& run_dir, Manifest& manifest,
                            const std::vector<RunRecord>& kept, std::vector<TaskInfo> task_list,
                            const SessionOptions& options) {
  const ProtocolConfig& config = manifest.protocol();
  const auto run_list = config.run_list();
  std::set<RunKey> done;
  for (const auto& r : kept) done.insert(r.run.key());
  std::vector<RunSpec> pending;
  for (const auto& run : run_list)
    if (!done.count(run.key())) pending.push_back(run);

  std::map<std::string, TaskInfo> tasks;
  for (auto& t : task_list) tasks.emplace(t.task, std::move(t));
  RunnerOptions runner_options;
  runner_options.executable = options.executable;
  runner_options.run_dir = run_dir;
  runner_options.jobs = options.jobs;
  runner_options.timeout_s = config.timeout_s;
  for (const auto& planner : config.external_planners)
    runner_options.external_planners.emplace(planner.name, planner);
  runner_options.clearance_m = config.clearance_m;
  for (const auto& v : config.variants) {
    runner_options.planner_arguments[v.name] = variant_arguments(v);
    runner_options.clearance_by_planner[v.name] = configure_planner(v).shortening.clearance_m;
  }
  ProtocolRunner runner(runner_options, std::move(tasks));

  ProtocolOutcome outcome;
  outcome.run_dir = run_dir;
  outcome.runs_total = static_cast<int>(run_list.size());
  {
    RunsCsvWriter sink(run_dir / kRuns);
    const int already = static_cast<int>(run_list.size() - pending.size());
    ProgressReporter progress(options.progress_stream, options.interactive, outcome.runs_total,
                              already, count_solved(kept));
    outcome.session = runner.run(pending, sink, progress);
  }
  manifest.end_session(iso_time_now(), outcome.session.interrupted);
  manifest.save(run_dir / kManifest);
  const MergedRuns merged = merge_runs({run_dir});
  outcome.runs_recorded = static_cast<int>(merged.records.size());
  write_tables(run_dir, merged, options.paper_table);
  return outcome;
}

}  // namespace

fs::path default_run_dir(const fs::path& root, const Shard& shard) {
  std::string name = local_time_now("%Y%m%d-%H%M%S");
  if (!shard.whole()) name += fmt::format("-shard-{}-of-{}", shard.index, shard.count);
  fs::path dir = root / name;
  for (int n = 2; fs::exists(dir); ++n) dir = root / fmt::format("{}-{}", name, n);
  return dir;
}

void create_run_dir(const fs::path& dir) {
  std::error_code ec;
  if (fs::exists(dir, ec))
    throw InputError("--out", "", quote(dir.string()) + " already exists (an earlier run is never "
                                                      "overwritten; use --resume to continue it)");
  if (dir.has_parent_path()) fs::create_directories(dir.parent_path(), ec);
  if (ec || !fs::create_directory(dir, ec) || ec)
    throw InputError("--out", "", "cannot create " + quote(dir.string()) +
                                      (ec ? ": " + ec.message() : std::string()));
  fs::create_directory(dir / "plans", ec);
  if (!ec) fs::create_directory(dir / "logs", ec);
  if (ec || ::access(dir.c_str(), W_OK) != 0)
    throw InputError("--out", "", quote(dir.string()) + " is not writable");
}

std::vector<TaskInfo> load_tasks(const ProtocolConfig& config) {
  std::vector<TaskInfo> tasks;
  for (const auto& t : config.tasks) tasks.push_back({t.task, t.scene_file, load_task_scene(t.scene_file)});
  return tasks;
}

ProtocolOutcome start_protocol(const ProtocolConfig& config, const fs::path& run_dir,
                               const SessionOptions& options) {
  auto tasks = load_tasks(config);  // a bad scene fails before the folder is created
  create_run_dir(run_dir);
  Manifest manifest(config, Session::starting_now(options.argv, options.jobs), run_dir);
  manifest.save(run_dir / kManifest);
  write_runs_csv(run_dir / kRuns, {});
  return run_session(run_dir, manifest, {}, std::move(tasks), options);
}

ProtocolOutcome resume_protocol(const fs::path& run_dir, const SessionOptions& options) {
  if (!fs::is_directory(run_dir))
    throw InputError("--resume", "", quote(run_dir.string()) + " is not a folder");
  Manifest manifest = Manifest::load(run_dir / kManifest);
  manifest.check_scene_hashes(run_dir / kManifest);  // the same scenes, or no resume
  for (const auto& v : manifest.protocol().variants) configure_planner(v);  // still valid overrides
  auto tasks = load_tasks(manifest.protocol());  // the scenes must load before anything is touched
  const RunsCsvContents contents = read_runs_csv(run_dir / kRuns);
  if (contents.dropped_truncated_row)
    spdlog::warn("{}: dropped a last row cut short by an interruption", (run_dir / kRuns).string());
  // A resumed file is rewritten clean (no half row) before new rows are appended, keeping each
  // run once.
  std::vector<RunRecord> kept;
  std::set<RunKey> seen;
  for (const auto& r : contents.records)
    if (seen.insert(r.run.key()).second) kept.push_back(r);
  fs::create_directories(run_dir / "plans");
  fs::create_directories(run_dir / "logs");
  write_runs_csv(run_dir / kRuns, kept);
  manifest.add_resume(Session::starting_now(options.argv, options.jobs));
  manifest.save(run_dir / kManifest);
  return run_session(run_dir, manifest, kept, std::move(tasks), options);
}

MergedRuns merge_runs(const std::vector<fs::path>& run_dirs) {
  MergedRuns merged;
  std::set<RunKey> seen;
  for (std::size_t d = 0; d < run_dirs.size(); ++d) {
    const fs::path runs = run_dirs[d] / kRuns;
    if (!fs::is_regular_file(runs)) throw InputError(runs.string(), "", "no runs.csv here");
    const FolderManifest manifest = read_folder_manifest(run_dirs[d]);
    extend_order(merged.task_order, manifest.tasks);
    extend_order(merged.planner_order, manifest.planners);
    merged.scene_files.insert(manifest.scene_files.begin(), manifest.scene_files.end());
    for (auto& r : read_runs_csv(runs).records) {
      if (!seen.insert(r.run.key()).second) {
        ++merged.duplicates;
        continue;
      }
      merged.records.push_back(std::move(r));
      merged.source.push_back(d);
    }
  }
  return merged;
}

void write_tables(const fs::path& out_dir, const MergedRuns& runs, const fs::path& paper_table) {
  const auto rows = make_table(runs.records, runs.task_order, runs.planner_order);
  std::vector<TableRow> paper;
  if (!paper_table.empty() && fs::is_regular_file(paper_table))
    paper = read_table_csv(paper_table);
  else if (!paper_table.empty())
    spdlog::warn("{}: the paper's table is missing; table.md has no paper columns",
                 paper_table.string());
  write_file_atomically(out_dir / "table.csv", table_csv(rows));
  write_file_atomically(out_dir / "table.md",
                        table_markdown(rows, paper, "SeGMan benchmark: " + out_dir.filename().string()));
  nlohmann::json manifest;
  if (std::ifstream in(out_dir / kManifest); in)
    manifest = nlohmann::json::parse(in, nullptr, /*allow_exceptions=*/false);
  write_ompl_logs(out_dir, runs.records, runs.task_order, runs.planner_order,
                  ompl_run_facts(manifest));
  const std::map<std::string, SuiteTask> suite = suite_tasks(runs.scene_files);
  if (suite.empty()) return;
  const auto summary = suite_summary(runs.records, suite, runs.planner_order);
  write_file_atomically(out_dir / "suite.csv", suite_summary_csv(summary));
  write_file_atomically(out_dir / "suite.md",
                        suite_summary_markdown(summary, "Generated suite: " + out_dir.filename().string()));
}

MergedRuns build_tables(const std::vector<fs::path>& run_dirs, const std::optional<fs::path>& out_dir,
                        const fs::path& paper_table) {
  if (run_dirs.empty()) throw InputError("table", "", "no run folder given");
  const bool in_place = !out_dir || (run_dirs.size() == 1 && fs::exists(*out_dir) &&
                                     fs::equivalent(run_dirs.front(), *out_dir));
  if (in_place && run_dirs.size() > 1)
    throw InputError("table", "--out", "merging several folders needs --out DIR");
  MergedRuns merged = merge_runs(run_dirs);
  if (in_place) {
    write_tables(run_dirs.front(), merged, paper_table);
    return merged;
  }
  const fs::path& out = *out_dir;
  if (fs::exists(out / kRuns))
    throw InputError("--out", "", quote(out.string()) + " already holds a runs.csv");
  std::error_code ec;
  fs::create_directories(out, ec);
  if (ec) throw InputError("--out", "", "cannot create " + quote(out.string()) + ": " + ec.message());
  // Plan paths are relative to the folder a runs.csv lives in: re-anchor them at `out`.
  for (std::size_t i = 0; i < merged.records.size(); ++i) {
    std::string& plan = merged.records[i].plan_file;
    if (!plan.empty())
      plan = fs::proximate(fs::absolute(run_dirs[merged.source[i]] / plan), fs::absolute(out))
                 .string();
  }
  write_runs_csv(out / kRuns, merged.records);
  nlohmann::ordered_json sources = nlohmann::ordered_json::array();
  for (const auto& dir : run_dirs) {
    // Relative to the merged folder: no absolute path of the machine in a run folder.
    nlohmann::ordered_json source = {
        {"folder", fs::absolute(dir).lexically_normal().lexically_relative(fs::absolute(out).lexically_normal()).generic_string()}};
    if (fs::is_regular_file(dir / kManifest)) source["manifest"] = Manifest::load(dir / kManifest).json();
    sources.push_back(source);
  }
  const nlohmann::ordered_json manifest = {{"merged_from", sources},
                                   {"task_order", merged.task_order},
                                   {"planner_order", merged.planner_order},
                                   {"duplicates_dropped", merged.duplicates},
                                   {"merged_at", iso_time_now()}};
  write_file_atomically(out / kManifest, manifest.dump(2) + "\n");
  write_tables(out, merged, paper_table);
  return merged;
}

}  // namespace segman::benchmark
