#include "benchmark/planner_variant.hpp"

#include "benchmark/single_run.hpp"
#include "parameter_table/parameter_table.hpp"
#include "scene/input_error.hpp"

#include <fstream>

namespace segman::benchmark {

namespace {

constexpr const char* kShortening = "shortening";

/// What the benchmark adds to every planner's parameters.
struct RunSettings {
  PlanShorteningParameters shortening;
};

void visit_parameters(RunSettings& p, ParameterVisitor& v) {
  group_field(v, kShortening, "plan shortening after planning, the same for every planner",
              p.shortening);
}

/// The items of a comma-separated list, commas inside brackets kept.
std::vector<std::string> split_items(const std::string& text, const std::string& option) {
  std::vector<std::string> items;
  std::string current;
  int depth = 0;
  for (char c : text) {
    if (c == '[') ++depth;
    if (c == ']' && --depth < 0) throw InputError(option, "", "unbalanced ']' in " + quote(text));
    if (c == ',' && depth == 0) {
      if (!current.empty()) items.push_back(current);
      current.clear();
      continue;
    }
    current += c;
  }
  if (depth != 0) throw InputError(option, "", "unbalanced '[' in " + quote(text));
  if (!current.empty()) items.push_back(current);
  return items;
}

bool valid_name(const std::string& name) {
  if (name.empty()) return false;
  for (char c : name)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' || c == '.'))
      return false;
  return true;
}

void check_base(const std::string& base, const std::string& option) {
  make_planner(base);  // InputError("--planner", ...) naming the registered planners
  (void)option;
}

nlohmann::json parse_settings(const std::vector<std::string>& settings, const std::string& source) {
  nlohmann::json flat = nlohmann::json::object();
  for (const auto& s : settings) {
    const auto eq = s.find('=');
    if (eq == std::string::npos || eq == 0)
      throw InputError(source, "", quote(s) + " is not KEY=VALUE");
    flat[s.substr(0, eq)] = parse_set_value(s.substr(eq + 1));
  }
  try {
    return nest_dotted_keys(flat);
  } catch (const ParameterError& e) {
    throw InputError(source, e.key(), e.what());
  }
}

}  // namespace

std::vector<PlannerVariant> parse_planner_list(const std::string& text, const std::string& option) {
  std::vector<PlannerVariant> variants;
  if (text == "all") {
    for (const auto& name : PlannerRegistry::instance().names()) variants.push_back({name, name});
    if (variants.empty()) throw InputError(option, "", "no planner is registered yet");
    return variants;
  }
  for (const std::string& item : split_items(text, option)) {
    PlannerVariant v;
    std::string spec = item;
    const auto eq = spec.find('=');
    const auto bracket = spec.find('[');
    if (eq != std::string::npos && (bracket == std::string::npos || eq < bracket)) {
      v.name = spec.substr(0, eq);
      spec = spec.substr(eq + 1);
    }
    const auto open = spec.find('[');
    v.base = spec.substr(0, open);
    if (open != std::string::npos) {
      if (spec.back() != ']') throw InputError(option, "", quote(item) + ": overrides must end with ']'");
      const std::string inside = spec.substr(open + 1, spec.size() - open - 2);
      v.overrides = parse_settings(split_items(inside, option), option + " " + quote(item));
    }
    if (v.name.empty() && open != std::string::npos)
      throw InputError(option, "", quote(item) + ": a variant with overrides needs a name, NAME=BASE[...]");
    if (v.name.empty()) v.name = v.base;
    if (!valid_name(v.name))
      throw InputError(option, "", quote(v.name) + " is not a planner name (letters, digits, - _ .)");
    check_base(v.base, option);
    for (const auto& known : variants)
      if (known.name == v.name) throw InputError(option, "", quote(v.name) + " is listed twice");
    variants.push_back(std::move(v));
  }
  if (variants.empty()) throw InputError(option, "", "no planner given");
  return variants;
}

std::vector<PlannerVariant> load_variants_file(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw InputError(file.string(), "", "cannot open the variants file");
  const nlohmann::json j = nlohmann::json::parse(in, nullptr, /*allow_exceptions=*/false);
  if (j.is_discarded()) throw InputError(file.string(), "", "not valid JSON");
  if (!j.is_object() || !j.contains("variants") || !j["variants"].is_array())
    throw InputError(file.string(), "variants", "must be a list of {name, planner, parameters}");
  std::vector<PlannerVariant> variants;
  for (std::size_t i = 0; i < j["variants"].size(); ++i) {
    const auto& e = j["variants"][i];
    const std::string field = "variants[" + std::to_string(i) + "]";
    if (!e.is_object() || !e.contains("name") || !e["name"].is_string() || !e.contains("planner") ||
        !e["planner"].is_string())
      throw InputError(file.string(), field, "needs a \"name\" and a \"planner\" (strings)");
    PlannerVariant v{e["name"].get<std::string>(), e["planner"].get<std::string>()};
    if (!valid_name(v.name))
      throw InputError(file.string(), field + ".name", quote(v.name) + " is not a planner name");
    if (e.contains("parameters")) {
      try {
        v.overrides = nest_dotted_keys(e["parameters"]);
      } catch (const ParameterError& err) {
        throw InputError(file.string(), field + ".parameters." + err.key(), err.what());
      }
    }
    if (!PlannerRegistry::instance().make(v.base, nlohmann::json::object()))
      throw InputError(file.string(), field + ".planner", "unknown planner " + quote(v.base));
    for (const auto& known : variants)
      if (known.name == v.name) throw InputError(file.string(), field + ".name", quote(v.name) + " is listed twice");
    variants.push_back(std::move(v));
  }
  if (variants.empty()) throw InputError(file.string(), "variants", "lists no variant");
  return variants;
}

nlohmann::json load_parameters_file(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw InputError(file.string(), "", "cannot open the parameters file");
  const nlohmann::json j = nlohmann::json::parse(in, nullptr, /*allow_exceptions=*/false);
  if (j.is_discarded()) throw InputError(file.string(), "", "not valid JSON");
  if (!j.is_object()) throw InputError(file.string(), "", "must be a JSON object of parameters");
  try {
    return nest_dotted_keys(j);
  } catch (const ParameterError& e) {
    throw InputError(file.string(), e.key(), e.what());
  }
}

nlohmann::json parse_set_options(const std::vector<std::string>& settings) {
  return parse_settings(settings, "--set");
}

ConfiguredPlanner configure_planner(const std::string& base, const std::vector<OverrideLayer>& layers) {
  check_base(base, "--planner");
  std::vector<OverrideLayer> all = layers;
  if (all.empty()) all.push_back({"--planner", nlohmann::json::object()});
  nlohmann::json accumulated = nlohmann::json::object();
  ConfiguredPlanner made;
  // Layer by layer, so that an error names the layer that brought the bad key.
  for (const OverrideLayer& layer : all) {
    accumulated = merge_overrides(accumulated, layer.overrides);
    nlohmann::json planner_part = accumulated;
    RunSettings settings;
    try {
      if (planner_part.contains(kShortening)) {
        apply_parameters(settings, nlohmann::json{{kShortening, planner_part[kShortening]}});
        planner_part.erase(kShortening);
      }
      made.planner = PlannerRegistry::instance().make(base, planner_part);
    } catch (const ParameterError& e) {
      throw InputError(layer.source, e.key(), e.what());
    }
    made.shortening = settings.shortening;
  }
  made.parameters = made.planner->parameters_json(false);
  made.parameters[kShortening] = parameters_to_json(made.shortening);
  return made;
}

ConfiguredPlanner configure_planner(const PlannerVariant& variant) {
  return configure_planner(variant.base, {{"--planner " + quote(variant.name), variant.overrides}});
}

nlohmann::ordered_json describe_parameters(const std::string& base, const nlohmann::json& overrides) {
  ConfiguredPlanner made = configure_planner(base, {{"--set", overrides}});
  nlohmann::ordered_json described = made.planner->parameters_json(true);
  RunSettings settings{made.shortening};
  const nlohmann::ordered_json run_settings = parameters_to_json(settings, true);
  for (const auto& [key, value] : run_settings.items()) described[key] = value;
  return described;
}

std::vector<std::string> variant_arguments(const PlannerVariant& variant) {
  std::vector<std::string> args = {"--planner", variant.name == variant.base
                                                    ? variant.name
                                                    : variant.name + "=" + variant.base};
  for (const auto& [key, value] : flatten_to_dotted_keys(variant.overrides)) {
    args.push_back("--set");
    args.push_back(key + "=" + value.dump());
  }
  return args;
}

}  // namespace segman::benchmark
