// Deadline and the status names of the planner interface (planner.hpp).
#include "planner/planner.hpp"

#include <limits>

namespace segman {

Deadline::Deadline(double seconds)
    : end_(Clock::now() + std::chrono::duration_cast<Clock::duration>(
                              std::chrono::duration<double>(seconds > 0.0 ? seconds : 0.0))),
      unlimited_(!(seconds > 0.0)) {}

bool Deadline::expired() const { return !unlimited_ && Clock::now() >= end_; }

std::function<bool()> Deadline::stop_condition() const {
  return [this] { return expired(); };
}

double Deadline::remaining_seconds() const {
  if (unlimited_) return std::numeric_limits<double>::infinity();
  const std::chrono::duration<double> left = end_ - Clock::now();
  return left.count() > 0.0 ? left.count() : 0.0;
}

const char* to_string(PlanningOutcome::Status status) {
  switch (status) {
    case PlanningOutcome::Status::Solved: return "solved";
    case PlanningOutcome::Status::Failed: return "failed";
    case PlanningOutcome::Status::Timeout: return "timeout";
  }
  return "unknown";
}

}  // namespace segman
