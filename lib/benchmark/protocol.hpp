// The benchmark protocol (docs/design.md) as three operations on a run folder:
//   start_protocol   a new folder: manifest.json, then every run of the list (runner), tables;
//   resume_protocol  an interrupted folder: the runs not yet in runs.csv, then tables;
//   build_tables     table.csv and table.md from the runs.csv of one or several (shard) folders.
//
// A run folder holds: manifest.json, runs.csv, plans/<stem>.json, logs/<stem>.log (the run's
// stdout+stderr) and logs/<stem>.result.json (its run report), table.csv, table.md, and
// logs/ompl/<task>.log (the runs as OMPL benchmark logs, ompl_log.hpp).
#pragma once

#include "benchmark/manifest.hpp"
#include "benchmark/protocol_runner.hpp"

#include <cstdio>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace segman::benchmark {

/// How this invocation runs (not part of the protocol: may differ between sessions).
struct SessionOptions {
  std::filesystem::path executable;   ///< segman_bench
  int jobs = 1;
  std::vector<std::string> argv;      ///< for manifest.json
  std::filesystem::path paper_table;  ///< table1.csv of the paper; empty or missing: no columns
  std::FILE* progress_stream = stderr;
  bool interactive = false;           ///< draw a progress bar (stderr is a terminal)
};

struct ProtocolOutcome {
  std::filesystem::path run_dir;
  int runs_total = 0;     ///< in the (shard's) run list
  int runs_recorded = 0;  ///< rows in runs.csv now
  RunnerSummary session;  ///< this invocation
};

/// `<root>/<YYYYmmdd-HHMMSS>` (with "-shard-K-of-N" for a shard), suffixed "-2", "-3", ... when a
/// folder of that name already exists: a default never lands on an earlier run.
std::filesystem::path default_run_dir(const std::filesystem::path& root, const Shard& shard);

/// Creates a new run folder with plans/ and logs/. InputError("--out", ...) when `dir` already
/// exists (an earlier run is never overwritten) or cannot be created or written.
void create_run_dir(const std::filesystem::path& dir);

/// Loads the scene of every task of `config` (load_task_scene: InputError on a bad scene).
std::vector<TaskInfo> load_tasks(const ProtocolConfig& config);

/// Creates `run_dir` (create_run_dir) and runs the whole protocol of `config` into it.
ProtocolOutcome start_protocol(const ProtocolConfig& config, const std::filesystem::path& run_dir,
                               const SessionOptions& options);

/// Continues the protocol of `run_dir` (its manifest.json): runs already in runs.csv (same task,
/// planner, repeat, seed) are kept and not repeated; a last row cut short by a killed runner is
/// dropped and its run repeated. InputError when `run_dir` is not a run folder.
ProtocolOutcome resume_protocol(const std::filesystem::path& run_dir, const SessionOptions& options);

/// The rows of the runs.csv of each folder, merged: a run (same key) found in several folders is
/// kept once (the first) and counted in `duplicates`.
struct MergedRuns {
  std::vector<RunRecord> records;
  std::vector<std::size_t> source;      ///< per record: index of its folder in run_dirs
  std::vector<std::string> task_order;     ///< from the folders' manifests, when present
  std::vector<std::string> planner_order;  ///< likewise
  int duplicates = 0;
  /// Task -> scene file, from the manifests (for the suite summary of generated scenes).
  std::map<std::string, std::filesystem::path> scene_files;
};
MergedRuns merge_runs(const std::vector<std::filesystem::path>& run_dirs);

/// Writes table.csv and table.md of `runs` into `out_dir`, logs/ompl/<task>.log (ompl_log.hpp,
/// with the facts of out_dir/manifest.json), and suite.csv and suite.md (suite_summary.hpp) when
/// some of its tasks are generated scenes.
void write_tables(const std::filesystem::path& out_dir, const MergedRuns& runs,
                  const std::filesystem::path& paper_table);

/// `segman_bench table DIR...`: one folder and no `out_dir`: its tables are rebuilt in place.
/// Several folders (shards): merged into `out_dir` (required), which gets runs.csv (plan paths
/// made relative to it), table.csv, table.md and a manifest.json listing its sources; `out_dir`
/// may exist but must not already hold a runs.csv. InputError on any violation.
MergedRuns build_tables(const std::vector<std::filesystem::path>& run_dirs,
                        const std::optional<std::filesystem::path>& out_dir,
                        const std::filesystem::path& paper_table);

}  // namespace segman::benchmark
