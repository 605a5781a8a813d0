#include "benchmark/run_status.hpp"

#include <array>
#include <utility>

namespace segman::benchmark {

namespace {
constexpr std::array<std::pair<RunStatus, std::string_view>, 5> kNames{{
    {RunStatus::Solved, "solved"},
    {RunStatus::Failed, "failed"},
    {RunStatus::Timeout, "timeout"},
    {RunStatus::Crashed, "crashed"},
    {RunStatus::Invalid, "invalid"},
}};
}  // namespace

std::string_view to_string(RunStatus status) {
  for (const auto& [s, name] : kNames)
    if (s == status) return name;
  return "unknown";
}

std::optional<RunStatus> parse_run_status(std::string_view text) {
  for (const auto& [s, name] : kNames)
    if (name == text) return s;
  return std::nullopt;
}

}  // namespace segman::benchmark
