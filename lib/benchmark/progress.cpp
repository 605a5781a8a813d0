#include "benchmark/progress.hpp"

#include <fmt/format.h>

#include <cmath>

namespace segman::benchmark {

ProgressReporter::ProgressReporter(std::FILE* stream, bool interactive, int total, int done,
                                   int solved)
    : stream_(stream), interactive_(interactive), total_(total), done_(done), solved_(solved) {
  refresh();
}

std::string ProgressReporter::format_duration(double seconds) {
  const long s = std::lround(std::max(0.0, seconds));
  if (s >= 3600) return fmt::format("{}h{:02}m", s / 3600, (s % 3600) / 60);
  if (s >= 60) return fmt::format("{}m{:02}s", s / 60, s % 60);
  return fmt::format("{}s", s);
}

void ProgressReporter::run_finished(const RunRecord& r) {
  ++done_;
  ++done_this_session_;
  if (r.status == RunStatus::Solved) ++solved_;
  // On a terminal only the runs that need a look (crashed, invalid) get a line above the bar.
  const bool notable = r.status == RunStatus::Crashed || r.status == RunStatus::Invalid;
  if (!interactive_ || notable) {
    std::string line = fmt::format("[{}/{}] {} {} r{} seed {}: {} in {:.3f} s", done_, total_,
                                   r.run.task, r.run.planner, r.run.repeat, r.run.seed,
                                   to_string(r.status), r.time_s);
    if (r.pnp) line += fmt::format(", {} PnP", *r.pnp);
    if (!r.reason.empty()) line += " (" + r.reason + ")";
    fmt::print(stream_, "{}{}\n", interactive_ ? "\r\x1b[K" : "", line);
  }
  if (interactive_) refresh();
  std::fflush(stream_);
}

void ProgressReporter::refresh() {
  if (!interactive_) return;
  constexpr int kWidth = 30;
  const int filled = total_ > 0 ? kWidth * done_ / total_ : kWidth;
  std::string eta = "--";
  if (done_this_session_ > 0) {
    // The rate of this session (resumed rows took no time here).
    const std::chrono::duration<double> elapsed = std::chrono::steady_clock::now() - start_;
    eta = format_duration(elapsed.count() / done_this_session_ * (total_ - done_));
  }
  fmt::print(stream_, "\r[{}{}] {}/{} runs, {} solved, ETA {}\x1b[K", std::string(filled, '#'),
             std::string(kWidth - filled, '.'), done_, total_, solved_, eta);
  std::fflush(stream_);
}

void ProgressReporter::finish() {
  if (interactive_) fmt::print(stream_, "\n");
  std::fflush(stream_);
}

}  // namespace segman::benchmark
