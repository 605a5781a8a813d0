// The scheduler of the protocol: runs each pending run in its own child process (at most `jobs`
// at a time), enforces the hard cutoff, judges each ended run (run_judgement.hpp) and appends its
// row to runs.csv the moment it ends.
//
// Cutoff: a run still going `timeout_s` after its process started (runner's clock) gets SIGTERM
// and, `kill_grace_s` later, SIGKILL; it is recorded as timeout. The runner sleeps in
// sigtimedwait until the next child ends, the next cutoff or grace expiry, or a stop signal, so it
// never waits past a cutoff.
//
// Interruption: SIGINT, SIGTERM or SIGHUP stop the protocol. The runs in flight are stopped the
// same way (SIGTERM, then SIGKILL after the grace) and are NOT recorded, so a resume runs them
// again; every row already written stays.
//
// Leftovers: once a run's process is reaped, its process group gets SIGKILL, so nothing it
// started (an external planner's helper, a grandchild ignoring SIGTERM) outlives the run.
#pragma once

#include "benchmark/external_planner.hpp"
#include "benchmark/progress.hpp"
#include "benchmark/protocol_parameters.hpp"
#include "benchmark/run_judgement.hpp"
#include "benchmark/run_record.hpp"

#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace segman::benchmark {

struct RunnerOptions {
  /// The segman_bench executable; each run executes its single-run command (run_command).
  std::filesystem::path executable;
  std::filesystem::path run_dir;  ///< holds plans/ and logs/
  int jobs = 1;
  double timeout_s = ProtocolParameters{}.timeout_s;
  double kill_grace_s = ProtocolParameters{}.kill_grace_s;
  double progress_refresh_s = ProtocolParameters{}.progress_refresh_s;
  /// The external planners by name: their runs execute their command (external_command)
  /// instead of the single-run command.
  std::map<std::string, ExternalPlanner> external_planners;
  /// The margin of the path bound the runner measures, metres: per planner (variant) name its
  /// own shortening.clearance_m (the margin its runs keep), else this one (external planners).
  double clearance_m = PlanShorteningParameters{}.clearance_m;
  std::map<std::string, double> clearance_by_planner;
  /// Per planner (variant) name: the arguments that select it in a run (variant_arguments:
  /// --planner NAME=BASE and its --set overrides); a planner not listed gets --planner NAME.
  std::map<std::string, std::vector<std::string>> planner_arguments;
};

/// The command line of one run: the single-run command of segman_bench, plus the files through
/// which the runner collects its result:
///   <exe> --scene <scene file> --planner P [--set K=V ...] --seed S --timeout T --plan-out F
///         --result-json R
std::vector<std::string> run_command(const RunnerOptions& options, const RunSpec& run,
                                     const TaskInfo& task, const RunFiles& files);

struct RunnerSummary {
  int recorded = 0;          ///< rows written in this call
  bool interrupted = false;  ///< a stop signal arrived
  int stop_signal = 0;       ///< which one
};

class ProtocolRunner {
 public:
  /// `tasks` by name: every RunSpec::task passed to run() must be there.
  ProtocolRunner(RunnerOptions options, std::map<std::string, TaskInfo> tasks);
  /// Runs `pending` in order; rows go to `sink`, progress to `progress`.
  RunnerSummary run(const std::vector<RunSpec>& pending, RunsCsvWriter& sink,
                    ProgressReporter& progress);

 private:
  double clearance_of(const std::string& planner) const;  ///< the margin of its path bound
  /// The scene file an external planner gets for `task`: its JSON file, or for scene_format rai
  /// the rai file export-rai writes once per task into the run folder's rai/ (the JSON file
  /// where the scene cannot be written as rai).
  std::filesystem::path scene_for(const ExternalPlanner& planner, const TaskInfo& task);
  RunnerOptions options_;
  std::map<std::string, TaskInfo> tasks_;
  std::map<std::string, std::filesystem::path> rai_scenes_;  ///< by task: scene_for's cache
};

}  // namespace segman::benchmark
