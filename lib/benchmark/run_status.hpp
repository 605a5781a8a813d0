// The status of one protocol run, as written in runs.csv.
#pragma once

#include <optional>
#include <string_view>

namespace segman::benchmark {

enum class RunStatus {
  Solved,   ///< the planner returned a plan and the validator accepted it
  Failed,   ///< the planner gave up (its reason is recorded)
  Timeout,  ///< past --timeout: the planner stopped itself or the runner cut it off
  Crashed,  ///< the run's process died (signal, abnormal exit code, no report)
  Invalid,  ///< the planner claimed a plan that the validator rejects
};

/// "solved", "failed", "timeout", "crashed", "invalid".
std::string_view to_string(RunStatus status);
/// The inverse of to_string; nullopt for any other text.
std::optional<RunStatus> parse_run_status(std::string_view text);

}  // namespace segman::benchmark
