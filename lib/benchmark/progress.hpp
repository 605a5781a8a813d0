// Progress of a protocol on stderr: a one-line bar (done/total, solved so far, ETA) redrawn in
// place when the stream is a terminal (crashed and invalid runs also get a line above it);
// otherwise one plain line per finished run, for CI logs.
#pragma once

#include "benchmark/run_record.hpp"

#include <chrono>
#include <cstdio>

namespace segman::benchmark {

class ProgressReporter {
 public:
  /// `total` runs in the protocol (or shard), `done`/`solved` of them already recorded (resume).
  /// `interactive`: draw the bar (pass isatty(fileno(stream))).
  ProgressReporter(std::FILE* stream, bool interactive, int total, int done, int solved);
  void run_finished(const RunRecord& record);
  /// Redraws the bar (the ETA moves while runs are going); no-op when not interactive.
  void refresh();
  /// Ends the bar's line.
  void finish();

  /// "1h02m", "3m05s", "12s": an ETA for humans.
  static std::string format_duration(double seconds);

 private:
  std::FILE* stream_;
  bool interactive_;
  int total_, done_, solved_;
  int done_this_session_ = 0;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

}  // namespace segman::benchmark
