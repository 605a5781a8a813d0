#include "benchmark/single_run.hpp"

#include "benchmark/csv.hpp"
#include "plan/validator.hpp"
#include "scene/input_error.hpp"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <chrono>
#include <fstream>

namespace segman::benchmark {

std::unique_ptr<Planner> make_planner(const std::string& name) {
  auto& registry = PlannerRegistry::instance();
  if (auto planner = registry.make(name)) return planner;
  std::string known;
  for (const auto& n : registry.names()) {
    if (!known.empty()) known += ", ";
    known += n;
  }
  throw InputError("--planner", "",
                   "unknown planner " + quote(name) + " (" +
                       (known.empty() ? std::string("no planner is registered yet")
                                      : "registered: " + known) +
                       ")");
}

PlanVerdict judge_claimed_plan(const Scene& scene, const Plan& plan) {
  PlanVerdict verdict;
  verdict.pnp = plan.pnp_count();
  if (const auto mismatch = task_mismatch(scene, plan)) {
    verdict.status = RunStatus::Invalid;
    verdict.reason = "plan rejected: " + *mismatch;
    return verdict;
  }
  const ValidationResult validation = validate_plan(scene, plan);
  if (validation.valid) {
    verdict.status = RunStatus::Solved;
  } else {
    verdict.status = RunStatus::Invalid;
    verdict.reason = "plan rejected by the validator: " + validation.summary;
  }
  return verdict;
}

SingleRunResult plan_once(const Scene& scene, Planner& planner, const std::string& planner_name,
                          std::uint64_t seed, double timeout_s) {
  const Deadline deadline(timeout_s);
  const auto start = std::chrono::steady_clock::now();
  PlanningOutcome outcome = planner.solve(scene, seed, deadline);
  const std::chrono::duration<double> elapsed = std::chrono::steady_clock::now() - start;

  SingleRunResult result;
  result.planning_time_s = elapsed.count();
  switch (outcome.status) {
    case PlanningOutcome::Status::Failed:
      result.status = RunStatus::Failed;
      result.reason = outcome.reason.empty() ? "the planner gave no reason" : outcome.reason;
      return result;
    case PlanningOutcome::Status::Timeout:
      result.status = RunStatus::Timeout;
      result.reason = outcome.reason.empty() ? fmt::format("stopped at the {} s deadline", timeout_s)
                                             : outcome.reason;
      return result;
    case PlanningOutcome::Status::Solved: break;
  }
  Plan& plan = outcome.plan;
  plan.task = scene.task;
  plan.planner = planner_name;
  plan.seed = seed;
  plan.planning_time_s = result.planning_time_s;
  const PlanVerdict verdict = judge_claimed_plan(scene, plan);
  result.pnp = verdict.pnp;
  result.plan = std::move(plan);
  if (timeout_s > 0.0 && result.planning_time_s > timeout_s) {
    result.status = RunStatus::Timeout;
    result.reason = fmt::format("plan delivered after the {} s cutoff", timeout_s);
  } else {
    result.status = verdict.status;
    result.reason = verdict.reason;
  }
  return result;
}

void save_run_report(const SingleRunResult& result, const std::filesystem::path& file) {
  nlohmann::json j;
  j["status"] = std::string(to_string(result.status));
  j["reason"] = result.reason;
  j["planning_time_s"] = result.planning_time_s;
  j["pnp"] = result.pnp ? nlohmann::json(*result.pnp) : nlohmann::json(nullptr);
  write_file_atomically(file, j.dump() + "\n");
}

SingleRunResult load_run_report(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw InputError(file.string(), "", "cannot open the run report");
  SingleRunResult result;
  try {
    const nlohmann::json j = nlohmann::json::parse(in);
    const auto status = parse_run_status(j.at("status").get<std::string>());
    if (!status) throw InputError(file.string(), "status", "unknown status");
    result.status = *status;
    result.reason = j.at("reason").get<std::string>();
    result.planning_time_s = j.at("planning_time_s").get<double>();
    if (!j.at("pnp").is_null()) result.pnp = j.at("pnp").get<int>();
  } catch (const nlohmann::json::exception& e) {
    throw InputError(file.string(), "", std::string("malformed run report: ") + e.what());
  }
  return result;
}

std::string single_run_line(const std::string& task, std::uint64_t seed,
                            const std::string& planner_name, const SingleRunResult& result) {
  std::string line = fmt::format("{} seed={} planner={} {}", task, seed, planner_name,
                                 to_string(result.status));
  if (!result.reason.empty()) line += " (" + result.reason + ")";
  line += fmt::format(" time={:.3f}s", result.planning_time_s);
  if (result.pnp) line += fmt::format(" pnp={}", *result.pnp);
  return line;
}

}  // namespace segman::benchmark
