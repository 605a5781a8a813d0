// The registry of planners and its built-in entries.
#include "planner/baselines/hmap_planner.hpp"
#include "planner/baselines/levit_planner.hpp"
#include "parameter_table/parameter_table.hpp"
#include "planner/planner.hpp"
#include "planner/segman_planner.hpp"

#include <algorithm>

namespace segman {

namespace {

/// Every built-in planner, listed explicitly (see planner.hpp: no static self-registration).
/// The planners of Table I, in the table's order. (The tests' diagnostic planners are registered
/// by their own build, tests/support/diagnostic_planners.hpp, never here.)
void register_builtin_planners(PlannerRegistry& registry) {
  registry.add_configurable(
      "segman", "SeGMan: adaptive subgoal selection (Phase I) + guided obstacle removal (Phase II)",
      [](const nlohmann::json& overrides) {
        SegmanParameters p;
        apply_parameters(p, overrides);
        return std::make_unique<SegmanPlanner>(std::move(p));
      });
  registry.add_configurable(
      "levit-random",
      "Levit et al. [1], random subgoals: forward search over pick-and-place subproblems",
      [](const nlohmann::json& overrides) {
        LevitParameters p;
        apply_parameters(p, overrides);
        return std::make_unique<LevitPlanner>(LevitPlanner::Subgoals::Random, std::move(p));
      });
  registry.add_configurable(
      "levit-bottleneck",
      "Levit et al. [1], bottleneck subgoals: forward search over pick-and-place subproblems",
      [](const nlohmann::json& overrides) {
        LevitParameters p;
        apply_parameters(p, overrides);
        return std::make_unique<LevitPlanner>(LevitPlanner::Subgoals::Bottleneck, std::move(p));
      });
  registry.add_configurable(
      "hmap", "H-MaP [2]: every object-path waypoint a subgoal, simple obstacle relocation",
      [](const nlohmann::json& overrides) {
        HmapParameters p;
        apply_parameters(p, overrides);
        return std::make_unique<HmapPlanner>(std::move(p));
      });
}

}  // namespace

PlannerRegistry& PlannerRegistry::instance() {
  static PlannerRegistry registry = [] {
    PlannerRegistry built_in;
    register_builtin_planners(built_in);
    return built_in;
  }();
  return registry;
}

void PlannerRegistry::add(const std::string& name, const std::string& description, Factory factory,
                          bool hidden) {
  // A planner without parameters takes no overrides.
  ConfigurableFactory configurable = [name, factory = std::move(factory)](const nlohmann::json& o) {
    if (!o.empty()) {
      const auto leaves = flatten_to_dotted_keys(o);
      throw ParameterError(leaves.empty() ? std::string() : leaves.front().first,
                           "unknown parameter (planner '" + name + "' has no parameters)");
    }
    return factory();
  };
  const auto same = [&name](const Entry& e) { return e.name == name; };
  const auto existing = std::find_if(entries_.begin(), entries_.end(), same);
  Entry entry{name, description, std::move(configurable), hidden};
  if (existing != entries_.end())
    *existing = std::move(entry);  // a later registration replaces an earlier one
  else
    entries_.push_back(std::move(entry));
}

void PlannerRegistry::add_configurable(const std::string& name, const std::string& description,
                                       ConfigurableFactory factory) {
  add(name, description, Factory{}, false);
  for (auto& e : entries_)
    if (e.name == name) e.factory = std::move(factory);
}

std::unique_ptr<Planner> PlannerRegistry::make(const std::string& name,
                                               const nlohmann::json& overrides) const {
  for (const auto& e : entries_)
    if (e.name == name) return e.factory(overrides);
  return nullptr;
}

std::vector<std::string> PlannerRegistry::names() const {
  std::vector<std::string> visible;
  for (const auto& e : entries_)
    if (!e.hidden) visible.push_back(e.name);
  return visible;
}

std::string PlannerRegistry::description(const std::string& name) const {
  for (const auto& e : entries_)
    if (e.name == name) return e.description;
  return {};
}

}  // namespace segman
