// Planner variants: a named planner plus parameter overrides, a planner of its own in runs.csv,
// the tables, the charts, the OMPL logs and the manifest. `--planner` lists them:
//   segman                                  the registered planner, its defaults
//   segman-slsqp=segman[komo.solver=slsqp]  NAME=BASE[KEY=VALUE,...]
//   segman-copy=segman                      a variant without overrides (the defaults)
// or a variants file (load_variants_file). Besides the planner's own parameters every variant
// has "shortening" (planner/plan_shortening.hpp), applied after planning by the benchmark.
#pragma once

#include "planner/plan_shortening.hpp"
#include "planner/planner.hpp"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

namespace segman::benchmark {

struct PlannerVariant {
  std::string name;  ///< as runs.csv and the tables show it
  std::string base;  ///< the registered planner
  nlohmann::json overrides = nlohmann::json::object();  ///< nested keys (see parameter_table.hpp)

  bool operator==(const PlannerVariant& o) const {
    return name == o.name && base == o.base && overrides == o.overrides;
  }
};

/// A layer of overrides and where it came from ("--set", a file, "--planner 'NAME'"), named in
/// the error when one of its keys is bad.
struct OverrideLayer {
  std::string source;
  nlohmann::json overrides = nlohmann::json::object();
};

/// The variants of a `--planner` text: comma-separated items (commas inside brackets belong to
/// the item), `all` for every listed planner. InputError(option, ...) for a malformed item, a
/// name used twice or an unknown base planner; the overrides are checked by configure_planner.
std::vector<PlannerVariant> parse_planner_list(const std::string& text,
                                               const std::string& option = "--planner");

/// A variants file: {"variants": [{"name": "segman-slsqp", "planner": "segman",
///   "parameters": {"komo.solver": "slsqp"}}, ...]} (parameters: dotted keys or nested objects).
/// InputError naming the file and the field.
std::vector<PlannerVariant> load_variants_file(const std::filesystem::path& file);

/// A parameters file: a JSON object of overrides (dotted keys or nested). InputError naming it.
nlohmann::json load_parameters_file(const std::filesystem::path& file);

/// `--set KEY=VALUE` texts as overrides (parse_set_value). InputError("--set", ...) for a text
/// without '=' or an empty key.
nlohmann::json parse_set_options(const std::vector<std::string>& settings);

/// A variant made: the planner, the shortening it runs with, and every parameter value.
struct ConfiguredPlanner {
  std::unique_ptr<Planner> planner;
  PlanShorteningParameters shortening;
  /// The planner's parameters and "shortening", values only (the manifest, the OMPL logs).
  nlohmann::ordered_json parameters;
};

/// Makes `base` with `layers` applied in order (later ones win). InputError(layer source, key,
/// problem) for an unknown key, a wrong type or a value out of range; also for an unknown base.
ConfiguredPlanner configure_planner(const std::string& base, const std::vector<OverrideLayer>& layers);
/// The same for a variant, whose own overrides are the last layer.
ConfiguredPlanner configure_planner(const PlannerVariant& variant);

/// The effective parameters of `base` with `overrides`, described (units, sources, ranges).
nlohmann::ordered_json describe_parameters(const std::string& base,
                                           const nlohmann::json& overrides = nlohmann::json::object());

/// The command-line arguments that make a single run (a child of the protocol) run `variant`:
/// --planner NAME=BASE (or NAME) and one --set KEY=VALUE per override, VALUE as JSON.
std::vector<std::string> variant_arguments(const PlannerVariant& variant);

}  // namespace segman::benchmark
