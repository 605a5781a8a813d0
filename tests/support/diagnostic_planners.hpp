// Diagnostic planners: test doubles for the benchmark runner's isolation (docs/design.md,
// "Isolation"). Each one misbehaves in exactly one documented way so that the runner's statuses
// (crashed, timeout, failed, invalid) can be exercised end to end. None of them plans: they never
// return a valid plan. They are not part of the shipped segman_bench: the tests register them
// (register_diagnostic_planners) in their own build of the command line,
// build/segman_bench_diagnostics, hidden there too (usable by name, never listed, never part of
// `--planner all`).
#pragma once

#include "planner/planner.hpp"

#include <cstddef>

namespace segman {

/// "diag-crash": calls std::abort() (SIGABRT), like a failed assertion or a corrupted heap.
class CrashingPlanner final : public Planner {
 public:
  std::string name() const override { return "diag-crash"; }
  PlanningOutcome solve(const Scene& scene, std::uint64_t seed, const Deadline& deadline) override;
};

/// "diag-hang": sleeps forever, ignoring the deadline, like a planner stuck in a loop that does
/// not poll it. Only an external cutoff (the runner's SIGTERM/SIGKILL) ends it.
class HangingPlanner final : public Planner {
 public:
  std::string name() const override { return "diag-hang"; }
  PlanningOutcome solve(const Scene& scene, std::uint64_t seed, const Deadline& deadline) override;
};

/// "diag-fail": returns Failed at once with a reason, like a planner that gives up cleanly.
class FailingPlanner final : public Planner {
 public:
  static constexpr const char* kReason = "diag-fail gives up on purpose";
  std::string name() const override { return "diag-fail"; }
  PlanningOutcome solve(const Scene& scene, std::uint64_t seed, const Deadline& deadline) override;
};

/// "diag-invalid": claims Solved with a plan that leaves the goal object where it is (the agent
/// stays put). The single run and the runner must both report it `invalid`: it exercises the rule
/// that only a validated plan counts as solved.
class InvalidPlanPlanner final : public Planner {
 public:
  std::string name() const override { return "diag-invalid"; }
  PlanningOutcome solve(const Scene& scene, std::uint64_t seed, const Deadline& deadline) override;
};

/// "diag-oom": runs out of memory. It caps its own address space at the current size plus
/// kHeadroomBytes (so it cannot hurt the machine), then allocates and touches blocks until an
/// allocation fails; the std::bad_alloc escapes and terminates the process (SIGABRT), as an
/// out-of-memory planner would die. Its peak RSS is then close to the headroom.
class OutOfMemoryPlanner final : public Planner {
 public:
  static constexpr std::size_t kHeadroomBytes = std::size_t{256} << 20;  // 256 MiB
  static constexpr std::size_t kBlockBytes = std::size_t{8} << 20;       // 8 MiB
  std::string name() const override { return "diag-oom"; }
  PlanningOutcome solve(const Scene& scene, std::uint64_t seed, const Deadline& deadline) override;
};

/// Adds the five diagnostics above to `registry`, hidden.
void register_diagnostic_planners(PlannerRegistry& registry);

}  // namespace segman
