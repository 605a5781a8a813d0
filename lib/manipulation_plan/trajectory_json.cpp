#include "manipulation_plan/trajectory_json.hpp"

#include "scene/input_error.hpp"
#include "scene/input_file.hpp"

#include <nlohmann/json.hpp>

#include <cmath>

namespace segman {
namespace {

constexpr const char* kFormat = "segman-timed-trajectory";
constexpr int kVersion = 1;

struct Limit {
  const char* key;
  double TrajectoryParameters::*field;
};
constexpr Limit kLimits[] = {{"agent_speed_mps", &TrajectoryParameters::agent_speed_mps},
                             {"agent_acceleration_mps2", &TrajectoryParameters::agent_acceleration_mps2},
                             {"carrying_speed_mps", &TrajectoryParameters::carrying_speed_mps},
                             {"carrying_acceleration_mps2", &TrajectoryParameters::carrying_acceleration_mps2},
                             {"bend_deviation_m", &TrajectoryParameters::bend_deviation_m}};

}  // namespace

std::filesystem::path trajectory_file_for(const std::filesystem::path& plan) {
  std::filesystem::path file = plan;
  if (file.extension() == ".json") file.replace_extension();
  file += ".trajectory.json";
  return file;
}

void save_trajectory(const TimedPlan& timed, const std::string& task, const TrajectoryParameters& parameters,
                     const std::filesystem::path& file) {
  nlohmann::ordered_json j;
  j["format"] = kFormat;
  j["format_version"] = kVersion;
  j["task"] = task;
  j["duration_s"] = timed.duration_s;
  nlohmann::ordered_json limits;
  for (const Limit& limit : kLimits) limits[limit.key] = parameters.*limit.field;
  j["limits"] = limits;
  nlohmann::ordered_json segments = nlohmann::ordered_json::array();
  for (const TimedSegment& segment : timed.segments) {
    nlohmann::ordered_json samples = nlohmann::ordered_json::array();
    for (const TimedPoint& s : segment.samples) {
      nlohmann::ordered_json row{s.t, s.agent.x(), s.agent.y()};
      if (s.body) {
        row.push_back(s.body->x());
        row.push_back(s.body->y());
      }
      samples.push_back(std::move(row));
    }
    segments.push_back({{"duration_s", segment.duration_s}, {"samples", std::move(samples)}});
  }
  j["segments"] = std::move(segments);
  write_text_file(file, j.dump() + "\n");
}

TrajectoryFile load_trajectory(const std::filesystem::path& path) {
  const std::string file = path.string();
  const nlohmann::json j = read_json_file(path);
  const auto fail = [&](const std::string& field, const std::string& problem) -> void {
    throw InputError(file, field, problem);
  };
  const auto number = [&](const nlohmann::json& value, const std::string& field) {
    if (!value.is_number() || !std::isfinite(value.get<double>())) fail(field, "expected a finite number");
    return value.get<double>();
  };
  const auto member = [&](const nlohmann::json& object, const char* name, const std::string& field) -> const nlohmann::json& {
    if (!object.is_object() || !object.contains(name)) fail(field, "missing");
    return object.at(name);
  };
  if (!j.is_object()) fail("(root)", "expected an object");
  const nlohmann::json& format = member(j, "format", "format");
  if (!format.is_string() || format.get<std::string>() != kFormat)
    fail("format", std::string("expected \"") + kFormat + "\"");
  const nlohmann::json& version = member(j, "format_version", "format_version");
  if (!version.is_number_integer() || version.get<int>() != kVersion)
    fail("format_version", "unsupported format_version " + version.dump() + " (expected 1)");
  TrajectoryFile result;
  const nlohmann::json& task = member(j, "task", "task");
  if (!task.is_string()) fail("task", "expected a string");
  result.task = task.get<std::string>();
  result.timed.duration_s = number(member(j, "duration_s", "duration_s"), "duration_s");
  const nlohmann::json& limits = member(j, "limits", "limits");
  for (const Limit& limit : kLimits) {
    const std::string field = std::string("limits.") + limit.key;
    const double value = number(member(limits, limit.key, field), field);
    if (!(value > 0.0)) fail(field, "must be positive");
    result.parameters.*limit.field = value;
  }
  const nlohmann::json& segments = member(j, "segments", "segments");
  if (!segments.is_array()) fail("segments", "expected an array");
  for (std::size_t k = 0; k < segments.size(); ++k) {
    const std::string at = "segments[" + std::to_string(k) + "]";
    TimedSegment segment;
    segment.duration_s = number(member(segments[k], "duration_s", at + ".duration_s"), at + ".duration_s");
    const nlohmann::json& samples = member(segments[k], "samples", at + ".samples");
    if (!samples.is_array()) fail(at + ".samples", "expected an array");
    for (std::size_t i = 0; i < samples.size(); ++i) {
      const std::string field = at + ".samples[" + std::to_string(i) + "]";
      const nlohmann::json& row = samples[i];
      if (!row.is_array() || (row.size() != 3 && row.size() != 5))
        fail(field, "expected [t, x, y] or [t, x, y, body x, body y]");
      TimedPoint point{number(row[0], field + "[0]"), Vec2(number(row[1], field + "[1]"), number(row[2], field + "[2]")),
                       std::nullopt};
      if (row.size() == 5) point.body = Vec2(number(row[3], field + "[3]"), number(row[4], field + "[4]"));
      segment.samples.push_back(point);
    }
    result.timed.segments.push_back(std::move(segment));
  }
  return result;
}

}  // namespace segman
