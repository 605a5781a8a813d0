// The constants of the benchmark protocol (paper section V, docs/design.md: "each task run 10 times; a
// run that passes 1000 s is aborted and counts as a failure"). Every default of the command line
// that shapes the protocol comes from here.
#pragma once

#include <cstdint>

namespace segman::benchmark {

struct ProtocolParameters {
  /// Repeats per task and planner: the paper runs each task 10 times (Table I).
  int repeats = 10;
  /// The paper's cutoff: a run still going after 1000 s is stopped and counts as a failure.
  double timeout_s = 1000.0;
  /// Seeds are seed = base_seed + repeat, repeat = 0 .. repeats-1 (run_list.hpp). With 1, the
  /// protocol's repeats use seeds 1..10, the seeds of bench_segman_tasks' default loop.
  std::uint64_t base_seed = 1;
  /// After the cutoff the run gets SIGTERM, then SIGKILL this much later if it is still alive.
  double kill_grace_s = 2.0;
  /// How often the terminal progress bar refreshes its ETA while no run finishes.
  double progress_refresh_s = 1.0;
  /// The planner of `--planner` when none is given.
  const char* planner = "segman";
  /// Where a run's folder goes when --out is not given (relative to the working directory).
  const char* out_root = "results/runs";
};

}  // namespace segman::benchmark
