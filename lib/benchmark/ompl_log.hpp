// The runs of a run folder as OMPL benchmark logs, so that OMPL's own tools read them:
// ompl_benchmark_statistics turns the logs into a benchmark database, Planner Arena plots it.
//
// One log per task (one OMPL "experiment": the problem), with every planner of the folder and
// one line per run, whatever its status: failed, timed-out, crashed and invalid runs are rows
// too. The layout is the one of OMPL's documentation ("The benchmark logfile format") as the
// parser of ompl_benchmark_statistics reads it:
//
//   segman-bench version <commit>
//   Experiment <task>
//   Running on <host>
//   Starting at <start time>
//   <<<| setup lines |>>>
//   <<<| cpu lines |>>>
//   <base seed> is the random seed
//   <timeout> seconds per run
//   inf MB per run                      (the runner sets no memory limit)
//   <repeats> runs per planner
//   <seconds> seconds spent to collect the data
//   1 enum type
//   status|solved|failed|timeout|crashed|invalid
//   <n> planners
//   <planner>
//   <k> common properties               (name = value: how the runs were made)
//   <m> properties for each run         (name TYPE, see ompl_run_properties())
//   <r> runs
//   v1; v2; ...; vm;                    (one line per run, empty where there is no value)
//   .
#pragma once

#include "benchmark/run_record.hpp"

#include <nlohmann/json.hpp>

#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace segman::benchmark {

/// The fixed parts of the logs.
struct OmplLogParameters {
  /// Where the logs go, relative to the run folder: beside the runs' own logs.
  const char* folder = "logs/ompl";
  /// The first word of the version line. The database's `version` column is this and the commit
  /// of the runs, so Planner Arena's version menu tells builds apart.
  const char* library = "segman-bench";
  /// The enum of the `status` property; its values are RunStatus in order (0 = solved). Planner
  /// Arena draws an attribute as stacked bars when an enum of its name exists.
  const char* status_enum = "status";
};

/// What a log says about how its runs were made, from the run folder's manifest.json (a merged
/// folder's: from the first folder it was merged from). Fields stay at their defaults when the
/// manifest does not say.
struct OmplRunFacts {
  std::string commit = "unknown";  ///< the git commit of the first session (+ "-dirty")
  std::vector<std::string> commits;  ///< every session's commit, in order, once each
  std::string hostname = "unknown";
  std::string cpu_model;
  int cores = 0;
  std::string start_time = "unknown";
  std::optional<double> timeout_s;
  std::optional<int> repeats;
  std::optional<std::uint64_t> base_seed;
  std::string seed_rule;
  std::string compiler, build_type, command_line;
  /// Task -> scene file.
  std::vector<std::pair<std::string, std::string>> scene_files;
  /// Per planner (variant) name: its registered planner, and every parameter value under its
  /// dotted key (the manifest's "planner_variants"; empty for a format 1 manifest).
  struct PlannerConfiguration {
    std::string base;
    std::vector<std::pair<std::string, std::string>> parameters;
    std::vector<std::string> arguments;  ///< the command-line arguments that select it
  };
  std::map<std::string, PlannerConfiguration> planners;
};
/// Facts from a manifest.json's contents (a run folder's or a merged folder's).
OmplRunFacts ompl_run_facts(const nlohmann::json& manifest);

/// One run property: its name and OMPL type (REAL, INTEGER, BOOLEAN or ENUM) as the log's
/// "properties for each run" lists them; the database column is the name with '_' for spaces.
struct OmplRunProperty {
  std::string name, type;
};
/// time REAL (planning time, s), solved BOOLEAN, status ENUM, pnp INTEGER, memory REAL (peak
/// RSS, MiB), solution length REAL (the agent's path in the plan, m), wall time REAL (s),
/// seed INTEGER, repeat INTEGER, object path length REAL (the goal object's, m), obstacle path
/// length REAL (the relocated obstacles' together, m), path length ratio REAL (the agent's path
/// over its lower bound), simplification time REAL (OMPL's name: the part of the planning time
/// spent shortening the plan, s), then the run's time breakdown (runs.csv's optimizer_s, rrt_s,
/// validation_s, validator_s, solver_runs, feasible_solver_runs; run_record.hpp): optimizer time
/// REAL, rrt time REAL, validation time REAL, validator time REAL (s), solver runs INTEGER,
/// feasible solver runs INTEGER, and last the plan's clearance (runs.csv's wall_clearance_m and
/// body_clearance_m, m): wall clearance REAL, body clearance REAL, and the plan's execution
/// duration (runs.csv's duration_s, s): execution duration REAL.
const std::vector<OmplRunProperty>& ompl_run_properties();

/// A run of one log: the record and, when solved, its agent path length (runs.csv's
/// agent_path_m, or for an older runs.csv the plan file's).
struct OmplRun {
  RunRecord record;
  std::optional<double> solution_length_m;
};

/// The log text of one task: `runs` are its runs, written per planner in `planner_order`
/// (planners not in it after, in the order they first appear); `experiment` is the log's
/// experiment name (one word).
std::string ompl_log_text(const std::string& experiment, const std::vector<OmplRun>& runs,
                          const std::vector<std::string>& planner_order, const OmplRunFacts& facts);

/// Writes <run_dir>/logs/ompl/<task>.log for every task of `records` (task names made file- and
/// log-safe: characters other than letters, digits, '.', '_' and '-' become '_'). A solved run
/// without agent_path_m has its plan file read, relative to `run_dir`, for the solution length;
/// one that cannot be read leaves it empty (with a warning). Returns the files written, in `task_order` then first appearance.
std::vector<std::filesystem::path> write_ompl_logs(const std::filesystem::path& run_dir,
                                                   const std::vector<RunRecord>& records,
                                                   const std::vector<std::string>& task_order,
                                                   const std::vector<std::string>& planner_order,
                                                   const OmplRunFacts& facts);

}  // namespace segman::benchmark
