#include "support/diagnostic_planners.hpp"

#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <memory>
#include <thread>
#include <vector>

namespace segman {

PlanningOutcome CrashingPlanner::solve(const Scene&, std::uint64_t, const Deadline&) {
  std::fputs("diag-crash: aborting on purpose\n", stderr);
  std::abort();
}

PlanningOutcome HangingPlanner::solve(const Scene&, std::uint64_t, const Deadline&) {
  std::fputs("diag-hang: sleeping forever, ignoring the deadline\n", stderr);
  for (;;) std::this_thread::sleep_for(std::chrono::seconds(1));
}

PlanningOutcome FailingPlanner::solve(const Scene&, std::uint64_t, const Deadline&) {
  PlanningOutcome outcome;
  outcome.status = PlanningOutcome::Status::Failed;
  outcome.reason = kReason;
  return outcome;
}

PlanningOutcome InvalidPlanPlanner::solve(const Scene& scene, std::uint64_t, const Deadline&) {
  PlanningOutcome outcome;
  outcome.status = PlanningOutcome::Status::Solved;
  Segment stay;
  stay.kind = Segment::Kind::Transit;
  stay.agent_path = {scene.agent.position};
  outcome.plan.segments.push_back(stay);
  return outcome;
}

namespace {

/// The process's current virtual memory size in bytes (first field of /proc/self/statm, pages).
std::size_t current_address_space_bytes() {
  std::ifstream statm("/proc/self/statm");
  std::size_t pages = 0;
  statm >> pages;
  return pages * static_cast<std::size_t>(sysconf(_SC_PAGESIZE));
}

}  // namespace

PlanningOutcome OutOfMemoryPlanner::solve(const Scene&, std::uint64_t, const Deadline&) {
  rlimit limit{};
  getrlimit(RLIMIT_AS, &limit);
  limit.rlim_cur = std::min<rlim_t>(limit.rlim_cur, current_address_space_bytes() + kHeadroomBytes);
  setrlimit(RLIMIT_AS, &limit);
  std::fputs("diag-oom: allocating until memory runs out\n", stderr);
  std::vector<std::unique_ptr<char[]>> blocks;
  for (;;) {
    blocks.emplace_back(new char[kBlockBytes]);  // throws std::bad_alloc at the cap
    std::memset(blocks.back().get(), 1, kBlockBytes);  // touch: count in the RSS
  }
}

void register_diagnostic_planners(PlannerRegistry& registry) {
  const auto diagnostic = [&registry](const char* name, const char* what, auto make) {
    registry.add(name, what, make, /*hidden=*/true);
  };
  diagnostic("diag-crash", "test double: aborts (SIGABRT)",
             [] { return std::make_unique<CrashingPlanner>(); });
  diagnostic("diag-hang", "test double: sleeps forever, ignoring the deadline",
             [] { return std::make_unique<HangingPlanner>(); });
  diagnostic("diag-fail", "test double: fails at once with a reason",
             [] { return std::make_unique<FailingPlanner>(); });
  diagnostic("diag-invalid", "test double: claims a plan the validator rejects",
             [] { return std::make_unique<InvalidPlanPlanner>(); });
  diagnostic("diag-oom", "test double: allocates until memory runs out",
             [] { return std::make_unique<OutOfMemoryPlanner>(); });
}

}  // namespace segman
