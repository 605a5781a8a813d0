#include "benchmark/run_judgement.hpp"

#include "benchmark/single_run.hpp"
#include "manipulation_plan/plan_json.hpp"
#include "scene/input_error.hpp"

#include <fmt/format.h>

#include <fstream>

namespace segman::benchmark {

namespace fs = std::filesystem;

RunFiles RunFiles::in(const fs::path& run_dir, const RunSpec& run) {
  const std::string stem = run.stem();
  return {run_dir / relative_plan(run), run_dir / "logs" / (stem + ".result.json"),
          run_dir / "logs" / (stem + ".log")};
}

std::string RunFiles::relative_plan(const RunSpec& run) { return "plans/" + run.stem() + ".json"; }

std::string last_log_line(const fs::path& log) {
  constexpr std::size_t kMaxLength = 200;
  std::ifstream in(log);
  std::string line, last;
  while (std::getline(in, line))
    if (line.find_first_not_of(" \t\r") != std::string::npos) last = line;
  if (last.size() > kMaxLength) last = last.substr(0, kMaxLength) + "...";
  return last;
}

namespace {

std::string with_log(std::string reason, const fs::path& log) {
  const std::string last = last_log_line(log);
  if (!last.empty()) reason += "; last output: " + last;
  return reason;
}

/// Rule 6 (and an external planner's exit 0): the runner's own validation of the plan file.
void judge_plan_file(const TaskInfo& task, const RunFiles& files, double clearance_m,
                     RunRecord& record) {
  try {
    const Plan plan = load_plan(files.plan);
    const PlanVerdict verdict = judge_claimed_plan(task.scene, plan);
    record.pnp = verdict.pnp;
    record.status = verdict.status;
    if (verdict.status != RunStatus::Solved) {
      record.reason = "runner's re-validation: " + verdict.reason;
    } else {
      record.reason.clear();
      // Measured on the plan the runner checked, like its PnP count.
      const PlanMeasures measures = measure_plan(task.scene, plan, clearance_m);
      record.agent_path_m = measures.lengths.agent_m;
      record.object_path_m = measures.lengths.object_m;
      record.obstacle_path_m = measures.lengths.obstacle_m;
      record.agent_path_bound_m = measures.agent_bound_m;
      record.agent_path_ratio = measures.agent_ratio;
      record.wall_clearance_m = measures.clearance.walls_m;
      record.body_clearance_m = measures.clearance.bodies_m;
      record.duration_s = measures.duration_s;
    }
  } catch (const InputError& e) {
    record.status = RunStatus::Invalid;
    record.reason = std::string("runner's re-validation: unreadable plan: ") + e.what();
  }
}

}  // namespace

RunRecord judge_run(const RunSpec& run, const TaskInfo& task, const RunFiles& files,
                    const EndedRun& ended, double clearance_m) {
  RunRecord record;
  record.run = run;
  record.paper_name = task.scene.paper_name;
  record.category = task.scene.category;
  record.wall_s = ended.wall_s;
  record.time_s = ended.wall_s;
  record.peak_rss_mib = ended.exit.peak_rss_mib;
  if (fs::exists(files.plan)) record.plan_file = RunFiles::relative_plan(run);

  if (ended.cut_off) {
    record.status = RunStatus::Timeout;
    record.reason = fmt::format("cut off by the runner at the {} s timeout", ended.timeout_s);
    return record;
  }
  if (ended.exit.signaled) {
    record.status = RunStatus::Crashed;
    record.reason = with_log("killed by " + describe_signal(ended.exit.signal), files.log);
    return record;
  }
  if (ended.external) {
    if (ended.exit.exit_code == 1) {
      record.status = RunStatus::Failed;
      record.reason = last_log_line(files.log);
      if (record.reason.empty()) record.reason = "not solved (exit code 1, no reason printed)";
    } else if (ended.exit.exit_code != 0) {
      record.status = RunStatus::Crashed;
      // The shell reports a command killed by signal N as exit code 128 + N.
      const int signal = ended.exit.exit_code - 128;
      const std::string code =
          signal > 0 && signal < NSIG
              ? fmt::format("exit code {} (a shell's code for a process killed by {})",
                            ended.exit.exit_code, describe_signal(signal))
              : fmt::format("exit code {}", ended.exit.exit_code);
      record.reason = with_log(code, files.log);
    } else if (!fs::is_regular_file(files.plan)) {
      record.status = RunStatus::Invalid;
      record.reason = "exit code 0 (a plan) but no plan file written";
    } else {
      judge_plan_file(task, files, clearance_m, record);
    }
    return record;
  }
  if (ended.exit.exit_code != 0 && ended.exit.exit_code != 1) {
    record.status = RunStatus::Crashed;
    record.reason = with_log(fmt::format("exit code {}", ended.exit.exit_code), files.log);
    return record;
  }
  SingleRunResult report;
  try {
    report = load_run_report(files.report);
  } catch (const InputError& e) {
    record.status = RunStatus::Crashed;
    record.reason = with_log(std::string("no usable run report: ") + e.what(), files.log);
    return record;
  }
  record.time_s = report.planning_time_s;
  if (report.status == RunStatus::Solved) record.shortening_s = report.shortening_s;
  // Where the time went is known for every run that reported, solved or not.
  record.profile = report.profile;
  record.pnp = report.pnp;
  record.status = report.status;
  record.reason = report.reason;
  if (report.status != RunStatus::Solved) return record;

  // The child says solved: check it independently on the plan file it wrote.
  judge_plan_file(task, files, clearance_m, record);
  return record;
}

}  // namespace segman::benchmark
