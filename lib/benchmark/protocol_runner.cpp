#include "benchmark/protocol_runner.hpp"

#include "scene/input_error.hpp"
#include "scene/rai_export.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <csignal>
#include <optional>
#include <stdexcept>

namespace segman::benchmark {

namespace {

using Clock = std::chrono::steady_clock;
using Seconds = std::chrono::duration<double>;

/// Blocks the signals the runner waits for with sigtimedwait (SIGCHLD for ended runs; SIGINT,
/// SIGTERM, SIGHUP to stop) for its lifetime, and restores the previous mask after.
class BlockedSignals {
 public:
  BlockedSignals() {
    sigemptyset(&waited_);
    for (const int s : {SIGCHLD, SIGINT, SIGTERM, SIGHUP}) sigaddset(&waited_, s);
    sigprocmask(SIG_BLOCK, &waited_, &previous_);
  }
  ~BlockedSignals() {
    // Drop the SIGCHLDs of reaped runs still pending, so they do not reach the caller.
    const timespec zero{0, 0};
    sigset_t chld;
    sigemptyset(&chld);
    sigaddset(&chld, SIGCHLD);
    while (sigtimedwait(&chld, nullptr, &zero) > 0) {
    }
    sigprocmask(SIG_SETMASK, &previous_, nullptr);
  }
  BlockedSignals(const BlockedSignals&) = delete;
  BlockedSignals& operator=(const BlockedSignals&) = delete;

  /// Waits at most `seconds` for one of the signals; returns it, or 0 on timeout.
  int wait(double seconds) const {
    seconds = std::clamp(seconds, 0.0, 3600.0);
    timespec ts{};
    ts.tv_sec = static_cast<time_t>(seconds);
    ts.tv_nsec = static_cast<long>((seconds - static_cast<double>(ts.tv_sec)) * 1e9);
    const int s = sigtimedwait(&waited_, nullptr, &ts);
    return s > 0 ? s : 0;
  }
  /// The mask a child should start with: the caller's own.
  const sigset_t& child_mask() const { return previous_; }

 private:
  sigset_t waited_{}, previous_{};
};

/// A run in flight.
struct ActiveRun {
  RunSpec run;
  RunFiles files;
  ChildProcess process;
  Clock::time_point start;
  std::optional<Clock::time_point> terminated;  ///< when SIGTERM was sent
  bool cut_off = false;                         ///< terminated because of the timeout
  bool killed = false;                          ///< SIGKILL sent: only its SIGCHLD is awaited
  bool external = false;                        ///< an external planner's run
};

}  // namespace

std::vector<std::string> run_command(const RunnerOptions& options, const RunSpec& run,
                                     const TaskInfo& task, const RunFiles& files) {
  std::vector<std::string> command{options.executable.string(), "--scene", task.scene_file.string()};
  const auto variant = options.planner_arguments.find(run.planner);
  if (variant != options.planner_arguments.end())
    command.insert(command.end(), variant->second.begin(), variant->second.end());
  else
    command.insert(command.end(), {"--planner", run.planner});
  command.insert(command.end(), {"--seed", std::to_string(run.seed), "--timeout",
                                 fmt::format("{}", options.timeout_s), "--plan-out",
                                 files.plan.string(), "--result-json", files.report.string()});
  return command;
}

double ProtocolRunner::clearance_of(const std::string& planner) const {
  const auto found = options_.clearance_by_planner.find(planner);
  return found != options_.clearance_by_planner.end() ? found->second : options_.clearance_m;
}

ProtocolRunner::ProtocolRunner(RunnerOptions options, std::map<std::string, TaskInfo> tasks)
    : options_(std::move(options)), tasks_(std::move(tasks)) {
  if (options_.jobs < 1) throw std::invalid_argument("ProtocolRunner: jobs must be >= 1");
  if (!(options_.timeout_s > 0.0)) throw std::invalid_argument("ProtocolRunner: timeout <= 0");
}

std::filesystem::path ProtocolRunner::scene_for(const ExternalPlanner& planner, const TaskInfo& task) {
  if (planner.scene_format != SceneFormat::Rai) return task.scene_file;
  const auto cached = rai_scenes_.find(task.task);
  if (cached != rai_scenes_.end()) return cached->second;
  std::filesystem::path file = options_.run_dir / "rai" / (task.task + ".g");
  try {
    std::filesystem::create_directories(file.parent_path());
    export_rai(task.scene, file, task.scene_file.string());
  } catch (const InputError&) {
    file = task.scene_file;  // not writable as rai (rai_export.hpp): the planner gets the JSON
  }
  return rai_scenes_[task.task] = file;
}

RunnerSummary ProtocolRunner::run(const std::vector<RunSpec>& pending, RunsCsvWriter& sink,
                                  ProgressReporter& progress) {
  RunnerSummary summary;
  const BlockedSignals signals;
  std::vector<ActiveRun> active;
  std::size_t next = 0;
  const auto as_duration = [](double seconds) {
    return std::chrono::duration_cast<Clock::duration>(Seconds(seconds));
  };
  const auto timeout = as_duration(options_.timeout_s), grace = as_duration(options_.kill_grace_s);

  const auto launch = [&](const RunSpec& run) {
    const TaskInfo& task = tasks_.at(run.task);
    RunFiles files = RunFiles::in(options_.run_dir, run);
    // A leftover of an interrupted earlier attempt must not be mistaken for this run's output.
    std::error_code ignored;
    for (const auto& f : {files.plan, files.report, files.log}) std::filesystem::remove(f, ignored);
    const auto external = options_.external_planners.find(run.planner);
    const bool is_external = external != options_.external_planners.end();
    SpawnExtras extras;
    if (is_external) {
      extras.working_dir = external->second.working_dir;
      for (const auto& [key, value] : external->second.environment) extras.environment.push_back(key + "=" + value);
      extras.max_file_bytes = ExternalPlannerParameters{}.max_file_bytes;
    }
    const auto argv = is_external ? external_command(external->second, scene_for(external->second, task), run.seed,
                                                     options_.timeout_s, files.plan)
                                  : run_command(options_, run, task, files);
    const auto start = Clock::now();
    active.push_back({run, files, ChildProcess::spawn(argv, files.log, signals.child_mask(), extras),
                      start, std::nullopt, false, false, is_external});
  };
  const auto terminate = [](ActiveRun& a, Clock::time_point now) {
    a.process.signal_group(SIGTERM);
    a.terminated = now;
  };

  for (;;) {
    while (!summary.interrupted && active.size() < static_cast<std::size_t>(options_.jobs) &&
           next < pending.size())
      launch(pending[next++]);
    if (active.empty()) break;

    // Reap the ended runs; record them unless the protocol is stopping.
    bool reaped = false;
    for (auto it = active.begin(); it != active.end();) {
      const auto exit = it->process.try_reap();
      if (!exit) {
        ++it;
        continue;
      }
      it->process.signal_group(SIGKILL);  // whatever the run left running
      if (!summary.interrupted) {
        const EndedRun ended{*exit, it->cut_off, Seconds(Clock::now() - it->start).count(),
                             options_.timeout_s, it->external};
        const RunRecord record =
            judge_run(it->run, tasks_.at(it->run.task), it->files, ended, clearance_of(it->run.planner));
        sink.write(record);
        ++summary.recorded;
        progress.run_finished(record);
      }
      it = active.erase(it);
      reaped = true;
    }
    // A slot came free: fill it before waiting. Waiting first left it empty until the next run
    // ended or the progress refresh woke the loop, which serialised a protocol with --jobs 2.
    if (reaped && !summary.interrupted && next < pending.size()) continue;

    // Cutoffs and grace expiries; find the next moment something is due.
    const auto now = Clock::now();
    auto next_due = now + as_duration(options_.progress_refresh_s);
    for (auto& a : active) {
      if (!a.terminated && now - a.start >= timeout) {
        a.cut_off = true;
        terminate(a, now);
      }
      if (a.terminated && !a.killed && now - *a.terminated >= grace) {
        a.process.signal_group(SIGKILL);
        a.killed = true;
      }
      if (a.killed) continue;
      const auto due = a.terminated ? *a.terminated + grace : a.start + timeout;
      next_due = std::min(next_due, std::max(due, now));
    }
    if (active.empty()) continue;

    const int s = signals.wait(
        std::chrono::duration_cast<Seconds>(next_due - Clock::now()).count());
    if (s == SIGINT || s == SIGTERM || s == SIGHUP) {
      if (!summary.interrupted) {
        summary.interrupted = true;
        summary.stop_signal = s;
        const auto at = Clock::now();
        for (auto& a : active)
          if (!a.terminated) terminate(a, at);
      } else {
        for (auto& a : active) {  // a second Ctrl-C: no grace
          a.process.signal_group(SIGKILL);
          a.killed = true;
        }
      }
    } else if (s == 0) {
      progress.refresh();
    }
  }
  progress.finish();
  return summary;
}

}  // namespace segman::benchmark
