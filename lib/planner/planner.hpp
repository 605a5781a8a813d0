// The planner interface: what every planner of the benchmark (SeGMan, and later the baselines of
// Table I) implements, and the registry that `--planner NAME` looks names up in.
#pragma once

#include "manipulation_plan/plan.hpp"
#include "planner/multi_object/multi_object_parameters.hpp"
#include "scene/scene.hpp"

#include <nlohmann/json.hpp>

#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace segman {

/// A wall-clock deadline that planners poll at their loop heads (the run's --timeout).
class Deadline {
 public:
  using Clock = std::chrono::steady_clock;
  /// A deadline `seconds` from now; seconds <= 0 means no deadline.
  explicit Deadline(double seconds);
  bool expired() const;
  double remaining_seconds() const;  ///< +inf without a deadline
  /// expired() as a stop condition for the motion primitives (RrtParameters::stop); it refers
  /// to this deadline, which must outlive it.
  std::function<bool()> stop_condition() const;

 private:
  Clock::time_point end_;
  bool unlimited_;
};

/// How a planning call ended. A `Solved` outcome is only a claim: the caller validates the plan
/// (plan/validator.hpp) before it reports success.
struct PlanningOutcome {
  enum class Status { Solved, Failed, Timeout };
  Status status = Status::Failed;
  Plan plan;           ///< the plan when solved (planning_time_s is filled by the caller)
  std::string reason;  ///< why not solved, one line
  /// For a failure: whether another attempt with other random draws may succeed (a budget ran
  /// out: an iteration, expansion or round limit), or not (no path and nothing movable).
  bool retry_may_help = true;
};

const char* to_string(PlanningOutcome::Status status);

class Planner {
 public:
  virtual ~Planner() = default;
  /// The registry name, e.g. "segman".
  virtual std::string name() const = 0;
  /// Plans for `scene`. Every random choice is drawn from `seed`: same seed, same plan.
  virtual PlanningOutcome solve(const Scene& scene, std::uint64_t seed, const Deadline& deadline) = 0;
  /// Every parameter value the planner runs with, as JSON (parameter_table/parameter_table.hpp;
  /// with `describe`, each with its unit, source, range and description). An empty object for a
  /// planner without parameters.
  virtual nlohmann::ordered_json parameters_json(bool describe = false) const {
    (void)describe;
    return nlohmann::ordered_json::object();
  }
  /// How a scene with several goal objects is placed one object at a time with this planner
  /// (multi_object/goal_object_sequence.hpp); part of the planner's parameters where it has any.
  virtual MultiObjectParameters multi_object_parameters() const { return {}; }
};

/// Planners by name. The built-in planners are listed explicitly in planner_registry.cpp (no
/// static self-registration: a static library would silently drop such translation units).
/// Hidden entries are diagnostics (e.g. planners that crash or hang on purpose, used by the tests
/// of the benchmark runner's isolation); they are not listed and not part of `--planner all`.
class PlannerRegistry {
 public:
  using Factory = std::function<std::unique_ptr<Planner>()>;
  /// A planner with parameters: made from the overrides of its defaults (nested JSON, see
  /// apply_parameters); throws ParameterError for a bad override.
  using ConfigurableFactory = std::function<std::unique_ptr<Planner>(const nlohmann::json&)>;
  static PlannerRegistry& instance();
  void add(const std::string& name, const std::string& description, Factory factory,
           bool hidden = false);
  void add_configurable(const std::string& name, const std::string& description,
                        ConfigurableFactory factory);
  /// nullptr for an unknown name. `overrides` (a JSON object) change the planner's parameters;
  /// ParameterError when one is bad, or when the planner has none and `overrides` is not empty.
  std::unique_ptr<Planner> make(const std::string& name,
                                const nlohmann::json& overrides = nlohmann::json::object()) const;
  /// The names of the non-hidden planners, in registration order.
  std::vector<std::string> names() const;
  std::string description(const std::string& name) const;

 private:
  struct Entry {
    std::string name, description;
    ConfigurableFactory factory;
    bool hidden;
  };
  std::vector<Entry> entries_;
};

}  // namespace segman
