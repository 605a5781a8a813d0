// One row of runs.csv: a finished run and what the runner recorded about it, and the file itself.
//
// Columns, in order:
//   task, paper_name, category, planner, repeat, seed, status, time_s, wall_s, pnp, peak_rss_mib,
//   plan_file, reason, agent_path_m, object_path_m, obstacle_path_m, agent_path_bound_m,
//   agent_path_ratio, shortening_s, optimizer_s, rrt_s, validation_s, validator_s, solver_runs,
//   feasible_solver_runs, refused_penetrating_carries, refused_without_free_grasp,
//   refused_unreachable_grasps, contact_exits, wall_clearance_m, body_clearance_m, duration_s
// time_s is the planning time the run reported (the paper's "computation time"); for a run that
// reported nothing (timeout cut by the runner, crash) it is the runner's wall time. wall_s is the
// runner's own clock from the start of the run's process to its end (process start and scene
// loading included). pnp is empty unless the run produced a plan. plan_file is relative to the
// run folder (plans/<stem>.json), empty when there is no plan. reason says why a run is not
// solved (empty when solved). The path columns are the plan's lengths in metres (plan/plan.hpp,
// plan_lengths): the agent's, the goal object's and the other carried bodies' together; empty
// unless the run is solved. agent_path_bound_m is a lower bound of the agent's path between the
// same endpoints of every segment (motion/shortest_path.hpp, agent_path_lower_bound) and
// agent_path_ratio the agent's path over it (>= 1; empty for a plan that does not move the
// agent). shortening_s is the part of time_s the run spent shortening its plan
// (planner/plan_shortening.hpp), as the run reported it. The last ten are the run's time
// breakdown as the child reported it (time_breakdown/time_breakdown.hpp), for every run with a report
// (empty for a run cut off or crashed): optimizer_s, rrt_s and validation_s are the parts of
// time_s spent inside KOrderProgram::optimize, the Bi-RRT and the dense checks of the optimizer's
// results; validator_s is the final validator's time, after time_s stopped; solver_runs counts the
// optimize calls and feasible_solver_runs those that ended within KomoParameters::
// resolve_violation; the three refusal counts are the pick-and-place attempts and problems refused
// before any solver run, and contact_exits the wedged Bi-RRT endpoints left by a contact exit
// (time_breakdown/time_breakdown.hpp). Folders written before these columns existed read with them empty
// (the refusal and exit counts, added later, as 0). wall_clearance_m and body_clearance_m are the
// solved plan's exact continuous clearance (manipulation_plan/clearance.hpp): the smallest signed
// distance of the agent or a carried body to a wall, and to a body it does not hold (grasp and
// release contacts excepted), metres, negative for a penetration; empty unless solved, or when
// nothing of that kind is near (no body in the scene), and in folders older than the columns.
// duration_s is how long a robot takes to follow the solved plan (manipulation_plan/
// trajectory.hpp, the default limits), seconds; empty unless solved, and in older folders.
#pragma once

#include "benchmark/run_list.hpp"
#include "benchmark/run_status.hpp"
#include "time_breakdown/time_breakdown.hpp"

#include <cstdio>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace segman::benchmark {

struct RunRecord {
  RunSpec run;
  std::string paper_name;
  std::string category;
  RunStatus status = RunStatus::Failed;
  double time_s = 0.0;
  double wall_s = 0.0;
  std::optional<int> pnp;
  double peak_rss_mib = 0.0;
  std::string plan_file;
  std::string reason;
  std::optional<double> agent_path_m;
  std::optional<double> object_path_m;
  std::optional<double> obstacle_path_m;
  std::optional<double> agent_path_bound_m;
  std::optional<double> agent_path_ratio;
  std::optional<double> shortening_s;
  /// The time-breakdown columns, all or none.
  std::optional<TimeBreakdown> profile;
  std::optional<double> wall_clearance_m;
  std::optional<double> body_clearance_m;
  std::optional<double> duration_s;
};

/// The time-breakdown fields of a run as text, in time_breakdown_fields() order (clocks to the
/// microsecond): runs.csv's columns and the OMPL logs' values; empty strings when it has none.
std::vector<std::string> run_profile_texts(const std::optional<TimeBreakdown>& profile);

/// The header line of runs.csv.
const std::vector<std::string>& runs_csv_columns();
/// The CSV line of `record` (reason flattened to one line).
std::string runs_csv_line(const RunRecord& record);

struct RunsCsvContents {
  std::vector<RunRecord> records;
  /// A last row cut short by a killed writer was dropped.
  bool dropped_truncated_row = false;
};
/// Reads runs.csv. A missing file reads as empty; a file without the header line or one of its
/// columns, and malformed rows, are an InputError naming the file (and the line and column).
/// Columns are found by name, so extra columns are ignored; the path and the time-breakdown
/// columns may be missing (an older runs.csv), and read as empty then.
RunsCsvContents read_runs_csv(const std::filesystem::path& path);
/// Rewrites runs.csv with exactly `records` (atomically).
void write_runs_csv(const std::filesystem::path& path, const std::vector<RunRecord>& records);

/// Appends rows to runs.csv, writing the header first when the file is new or empty, and pushes
/// every row to the operating system the moment it is written: a killed runner loses no row.
class RunsCsvWriter {
 public:
  explicit RunsCsvWriter(const std::filesystem::path& path);
  ~RunsCsvWriter();
  RunsCsvWriter(const RunsCsvWriter&) = delete;
  RunsCsvWriter& operator=(const RunsCsvWriter&) = delete;
  void write(const RunRecord& record);

 private:
  std::filesystem::path path_;
  std::FILE* file_ = nullptr;
};

}  // namespace segman::benchmark
