#include "benchmark/external_planner.hpp"

#include "scene/input_error.hpp"
#include "scene/input_file.hpp"

#include <fmt/format.h>

#include <cctype>
#include <set>

namespace segman::benchmark {

namespace fs = std::filesystem;

namespace {

constexpr const char* kExecPrefix = "exec:";

std::string string_field(const nlohmann::json& entry, const char* key, bool required,
                         const std::string& file, const std::string& field) {
  if (!entry.contains(key)) {
    if (required) throw InputError(file, field + "." + key, "missing");
    return "";
  }
  if (!entry[key].is_string()) throw InputError(file, field + "." + key, "not a string");
  return entry[key].get<std::string>();
}

}  // namespace

void check_planner_name(const std::string& name, const std::string& where, const std::string& field) {
  const ExternalPlannerParameters limits;
  const auto bad = [&](const std::string& why) {
    return InputError(where, field, "planner name " + quote(name) + " " + why);
  };
  if (name.empty()) throw bad("is empty");
  if (name.size() > limits.max_name_length)
    throw bad(fmt::format("is longer than {} characters", limits.max_name_length));
  for (const char c : name)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.'))
      throw bad("may hold only letters, digits, '_', '-' and '.' (it names the run's files)");
  if (name.front() == '.' || name.front() == '-') throw bad("may not start with '.' or '-'");
  if (name == "all") throw bad("is reserved (--planner all)");
}

std::string to_string(SceneFormat format) { return format == SceneFormat::Rai ? "rai" : "json"; }

SceneFormat parse_scene_format(const std::string& text, const std::string& where, const std::string& field) {
  if (text == "json") return SceneFormat::Json;
  if (text == "rai") return SceneFormat::Rai;
  throw InputError(where, field, quote(text) + " is not a scene format (json or rai)");
}

nlohmann::ordered_json ExternalPlanner::to_json() const {
  nlohmann::ordered_json env = nlohmann::ordered_json::object();
  for (const auto& [key, value] : environment) env[key] = value;
  return {{"name", name},
          {"command", command},
          {"description", description},
          {"working_dir", working_dir.string()},
          {"environment", env},
          {"scene_format", to_string(scene_format)}};
}

ExternalPlanner ExternalPlanner::from_json(const nlohmann::json& json, const std::string& file,
                                           const std::string& field) {
  if (!json.is_object()) throw InputError(file, field, "not an object");
  static const std::set<std::string> known{"name", "command", "description", "working_dir",
                                           "environment", "scene_format"};
  for (const auto& item : json.items())
    if (!known.count(item.key())) throw InputError(file, field + "." + item.key(), "unknown key");
  ExternalPlanner p;
  p.name = string_field(json, "name", true, file, field);
  check_planner_name(p.name, file, field + ".name");
  p.command = string_field(json, "command", true, file, field);
  if (p.command.find_first_not_of(" \t") == std::string::npos)
    throw InputError(file, field + ".command", "empty");
  p.description = string_field(json, "description", false, file, field);
  if (json.contains("scene_format"))
    p.scene_format = parse_scene_format(string_field(json, "scene_format", true, file, field), file,
                                        field + ".scene_format");
  p.working_dir = string_field(json, "working_dir", false, file, field);
  if (json.contains("environment")) {
    const auto& env = json["environment"];
    if (!env.is_object()) throw InputError(file, field + ".environment", "not an object");
    for (const auto& item : env.items()) {
      const std::string where = field + ".environment." + item.key();
      if (!item.value().is_string()) throw InputError(file, where, "not a string");
      if (item.key().empty() || item.key().find('=') != std::string::npos)
        throw InputError(file, where, "not a variable name");
      p.environment[item.key()] = item.value().get<std::string>();
    }
  }
  return p;
}

bool is_exec_planner(const std::string& text) { return text.rfind(kExecPrefix, 0) == 0; }

ExternalPlanner parse_exec_planner(const std::string& text) {
  const std::string body = text.substr(std::string(kExecPrefix).size());
  const auto equals = body.find('=');
  if (equals == std::string::npos)
    throw InputError("--planner", "", quote(text) + " is not exec:NAME=COMMAND");
  ExternalPlanner p;
  p.name = body.substr(0, equals);
  check_planner_name(p.name, "--planner", "");
  p.command = body.substr(equals + 1);
  if (p.command.find_first_not_of(" \t") == std::string::npos)
    throw InputError("--planner", "", quote(text) + ": the command is empty");
  p.working_dir = fs::current_path();
  return p;
}

std::vector<ExternalPlanner> load_planners_file(const fs::path& file) {
  const nlohmann::json json = read_json_file(file);
  const std::string name = file.string();
  if (!json.is_object()) throw InputError(name, "", "not an object");
  for (const auto& item : json.items())
    if (item.key() != "planners") throw InputError(name, item.key(), "unknown key");
  if (!json.contains("planners") || !json["planners"].is_array() || json["planners"].empty())
    throw InputError(name, "planners", "missing, or not a non-empty array");
  const fs::path folder = fs::absolute(file).parent_path();
  std::vector<ExternalPlanner> planners;
  std::set<std::string> names;
  for (std::size_t i = 0; i < json["planners"].size(); ++i) {
    const std::string field = fmt::format("planners[{}]", i);
    ExternalPlanner p = ExternalPlanner::from_json(json["planners"][i], name, field);
    if (!names.insert(p.name).second)
      throw InputError(name, field + ".name", quote(p.name) + " is defined twice");
    p.working_dir = p.working_dir.empty() ? folder : (folder / p.working_dir).lexically_normal();
    if (!fs::is_directory(p.working_dir))
      throw InputError(name, field + ".working_dir", quote(p.working_dir.string()) + " is not a folder");
    planners.push_back(std::move(p));
  }
  return planners;
}

std::vector<std::string> external_command(const ExternalPlanner& planner, const fs::path& scene_file,
                                          std::uint64_t seed, double timeout_s,
                                          const fs::path& plan_out) {
  return {ExternalPlannerParameters{}.shell,
          "-c",
          planner.command + " \"$@\"",
          "sh",
          "--scene",
          fs::absolute(scene_file).string(),
          "--seed",
          std::to_string(seed),
          "--timeout",
          fmt::format("{}", timeout_s),
          "--plan-out",
          fs::absolute(plan_out).string()};
}

}  // namespace segman::benchmark
