#include "benchmark/single_run.hpp"

#include "benchmark/csv.hpp"
#include "motion/shortest_path.hpp"
#include "manipulation_plan/trajectory.hpp"
#include "manipulation_plan/validator.hpp"
#include "planner/multi_object/goal_object_sequence.hpp"
#include "scene/input_error.hpp"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <chrono>
#include <cmath>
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

PlanMeasures measure_plan(const Scene& scene, const Plan& plan, double clearance_m) {
  PlanMeasures measures;
  measures.lengths = plan_lengths(scene, plan);
  measures.agent_bound_m = agent_path_lower_bound(scene, plan, clearance_m);
  measures.clearance = plan_clearance(scene, plan);
  measures.duration_s = time_plan(plan).duration_s;
  // Below a micrometre the bound is rounding: a plan whose agent does not move has no ratio.
  if (measures.agent_bound_m > 1e-6)
    measures.agent_ratio = measures.lengths.agent_m / measures.agent_bound_m;
  return measures;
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
                          std::uint64_t seed, double timeout_s,
                          const PlanShorteningParameters& shortening) {
  using Clock = std::chrono::steady_clock;
  const Deadline deadline(timeout_s);
  reset_time_breakdown();
  const auto start = Clock::now();
  PlanningOutcome outcome = plan_goal_objects(planner, scene, seed, deadline);
  SingleRunResult result;
  std::optional<Plan> claimed;  // as the planner made it, judged first (after the clock stops)
  if (outcome.status == PlanningOutcome::Status::Solved && shortening.enabled) {
    claimed = outcome.plan;
    const auto shortening_start = Clock::now();
    result.shortening = shorten_plan(scene, outcome.plan, shortening, deadline);
    result.shortening_s = std::chrono::duration<double>(Clock::now() - shortening_start).count();
  }
  const std::chrono::duration<double> elapsed = Clock::now() - start;
  result.planning_time_s = elapsed.count();
  result.profile = time_breakdown();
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
  // The shortening replaces a segment only by one the validator accepts, so it could make a
  // claim valid that was not: the planner's own plan is judged first, and an invalid one is the
  // run's plan and verdict.
  const auto stamp = [&](Plan& plan) {
    plan.task = scene.task;
    plan.planner = planner_name;
    plan.seed = seed;
    plan.planning_time_s = result.planning_time_s;
  };
  // The final validator's time is the profile's too, outside the planning time.
  const auto judge = [&](const Plan& claim) {
    const ScopedTimer timer(&TimeBreakdown::validator_s);
    return judge_claimed_plan(scene, claim);
  };
  Plan& plan = outcome.plan;
  stamp(plan);
  PlanVerdict verdict;
  if (claimed) {
    stamp(*claimed);
    verdict = judge(*claimed);
    if (verdict.status != RunStatus::Solved) {
      plan = std::move(*claimed);
      result.shortening.reset();
    }
  }
  if (!claimed || verdict.status == RunStatus::Solved) verdict = judge(plan);
  result.profile->validator_s = time_breakdown().validator_s;
  result.pnp = verdict.pnp;
  result.plan = std::move(plan);
  if (timeout_s > 0.0 && result.planning_time_s > timeout_s) {
    result.status = RunStatus::Timeout;
    result.reason = fmt::format("plan delivered after the {} s cutoff", timeout_s);
  } else {
    result.status = verdict.status;
    result.reason = verdict.reason;
  }
  if (result.status == RunStatus::Solved) result.measures = measure_plan(scene, *result.plan, shortening.clearance_m);
  return result;
}

void save_run_report(const SingleRunResult& result, const std::filesystem::path& file) {
  nlohmann::json j;
  j["status"] = std::string(to_string(result.status));
  j["reason"] = result.reason;
  j["planning_time_s"] = result.planning_time_s;
  j["pnp"] = result.pnp ? nlohmann::json(*result.pnp) : nlohmann::json(nullptr);
  j["shortening_s"] = result.shortening_s;
  if (const auto& p = result.profile) {
    for (const TimeBreakdownField& field : time_breakdown_fields()) {
      if (field.clock) j[field.column] = (*p).*field.clock;
      else j[field.column] = (*p).*field.count;
    }
  }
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
    result.shortening_s = j.value("shortening_s", 0.0);
    if (j.contains(time_breakdown_fields().front().column)) {  // written together, or not at all
      TimeBreakdown p;
      for (const TimeBreakdownField& field : time_breakdown_fields()) {
        if (field.clock) p.*field.clock = j.at(field.column).get<double>();
        else p.*field.count = j.at(field.column).get<int>();
      }
      result.profile = p;
    }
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
  if (result.measures) {
    line += fmt::format(" path={:.2f}m", result.measures->lengths.agent_m);
    if (result.measures->agent_ratio) line += fmt::format(" ratio={:.3f}", *result.measures->agent_ratio);
    const PlanClearance& c = result.measures->clearance;
    if (std::isfinite(c.walls_m)) line += fmt::format(" wall_clearance={:.2f}mm", c.walls_m * 1e3);
    if (std::isfinite(c.bodies_m)) line += fmt::format(" body_clearance={:.2f}mm", c.bodies_m * 1e3);
    line += fmt::format(" duration={:.1f}s", result.measures->duration_s);
  }
  return line;
}

}  // namespace segman::benchmark
