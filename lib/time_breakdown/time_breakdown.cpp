#include "time_breakdown/time_breakdown.hpp"

#include <algorithm>
#include <vector>

namespace segman {

namespace {

thread_local TimeBreakdown profile;
/// The clocks with a timer open on this thread (at most one per clock).
thread_local std::vector<double TimeBreakdown::*> open_clocks;

}  // namespace

TimeBreakdown& time_breakdown() { return profile; }

void reset_time_breakdown() { profile = TimeBreakdown{}; }

ScopedTimer::ScopedTimer(double TimeBreakdown::*clock) : start_(std::chrono::steady_clock::now()) {
  if (std::find(open_clocks.begin(), open_clocks.end(), clock) != open_clocks.end()) return;
  open_clocks.push_back(clock);
  clock_ = clock;
  total_ = &(profile.*clock);
}

ScopedTimer::ScopedTimer(double& total)
    : total_(&total), start_(std::chrono::steady_clock::now()) {}

ScopedTimer::~ScopedTimer() {
  if (!total_) return;
  *total_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  if (clock_) open_clocks.erase(std::find(open_clocks.begin(), open_clocks.end(), clock_));
}

}  // namespace segman
