// From an ended child process to a row of runs.csv: the runner's verdict on one run.
//
// Rules, in order (the first that applies decides):
//   1. the runner cut the run off at --timeout            -> timeout
//   2. the process died by a signal                       -> crashed ("SIGSEGV ...")
//   3. it exited with a code other than 0 or 1, or left no
//      readable run report                                -> crashed
//   4. the report says failed or timeout                  -> as reported
//   5. the report says invalid                            -> invalid
//   6. the report says solved: the runner loads the plan file and validates it itself; only if
//      that passes is the row solved, otherwise invalid.
// An external planner's run (external_planner.hpp) has no report; rules 3-6 become:
//   3. exit code 1                                        -> failed, the last line it printed
//                                                            as the reason
//   4. any other exit code but 0                          -> crashed
//   5. exit code 0: it claims a plan; the runner loads and validates the plan file (a missing,
//      unreadable or oversized file is invalid), solved only if that passes.
// Its time_s is the runner's wall time (it reports no planning time).
#pragma once

#include "benchmark/child_process.hpp"
#include "benchmark/run_record.hpp"
#include "planner/plan_shortening.hpp"
#include "scene/scene.hpp"

#include <filesystem>
#include <string>

namespace segman::benchmark {

/// A task of the protocol: its name, its scene file and the scene itself (loaded once by the
/// runner, for the independent re-validation of plans).
struct TaskInfo {
  std::string task;
  std::filesystem::path scene_file;
  Scene scene;
};

/// The files of one run inside the run folder.
struct RunFiles {
  std::filesystem::path plan;    ///< plans/<stem>.json (written by the child when it has a plan)
  std::filesystem::path report;  ///< logs/<stem>.result.json (the child's run report)
  std::filesystem::path log;     ///< logs/<stem>.log (the child's stdout and stderr)
  static RunFiles in(const std::filesystem::path& run_dir, const RunSpec& run);
  /// The plan path as written in runs.csv: relative to the run folder.
  static std::string relative_plan(const RunSpec& run);
};

/// What the runner observed of an ended run.
struct EndedRun {
  ChildExit exit;
  bool cut_off = false;  ///< the runner stopped it at the timeout
  double wall_s = 0.0;   ///< runner's clock, process start to reap
  double timeout_s = 0.0;
  bool external = false;  ///< an external planner's run: no run report (rules above)
};

RunRecord judge_run(const RunSpec& run, const TaskInfo& task, const RunFiles& files,
                    const EndedRun& ended, double clearance_m = PlanShorteningParameters{}.clearance_m);

/// The last non-empty line of a log file (for crash reasons), at most ~200 characters.
std::string last_log_line(const std::filesystem::path& log);

}  // namespace segman::benchmark
