#include "manipulation_plan/plan_json.hpp"
#include "scene/input_file.hpp"

#include "scene/input_error.hpp"

#include <cmath>
#include <cstdio>
#include <initializer_list>
#include <stdexcept>
#include <utility>

namespace segman {
namespace {

using nlohmann::json;

// The keys of the format, shared by reader and writer.
namespace key {
constexpr const char* kFormatVersion = "format_version";
constexpr const char* kTask = "task";
constexpr const char* kPlanner = "planner";
constexpr const char* kSeed = "seed";
constexpr const char* kPlanningTime = "planning_time_s";
constexpr const char* kPnpCount = "pnp_count";
constexpr const char* kSegments = "segments";
constexpr const char* kKind = "kind";
constexpr const char* kObject = "object";
constexpr const char* kOffset = "offset";
constexpr const char* kAgentPath = "agent_path";
}  // namespace key

constexpr const char* kTransit = "transit";
constexpr const char* kTransfer = "transfer";

std::string format_metres(double x) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%g m", x);
  return buffer;
}

std::string indexed(const std::string& path, std::size_t i) {
  return path + "[" + std::to_string(i) + "]";
}
/// The JSON path of member `name` of the object at `path`; the name may be the user's (an
/// unknown key).
std::string member_path(const std::string& path, const std::string& name) {
  return path.empty() ? printable(name) : path + "." + printable(name);
}

/// Reads one plan document, naming `file` and the JSON path of the offending field on error.
class PlanReader {
 public:
  explicit PlanReader(std::string file) : file_(std::move(file)) {}

  Plan read(const json& root) const {
    expect_object(root, "");
    expect_only(root, "",
                {key::kFormatVersion, key::kTask, key::kPlanner, key::kSeed, key::kPlanningTime,
                 key::kPnpCount, key::kSegments});
    const json& version = member(root, "", key::kFormatVersion);
    expect_type(version.is_number_integer(), version, key::kFormatVersion, "an integer");
    if (version.get<std::int64_t>() != Plan::kFormatVersion)
      fail(key::kFormatVersion, "unsupported format_version " + version.dump() + " (expected " +
                                    std::to_string(Plan::kFormatVersion) + ")");
    Plan plan;
    plan.task = string_of(member(root, "", key::kTask), key::kTask);
    plan.planner = string_of(member(root, "", key::kPlanner), key::kPlanner);
    plan.seed = unsigned_of(member(root, "", key::kSeed), key::kSeed);
    plan.planning_time_s = number_of(member(root, "", key::kPlanningTime), key::kPlanningTime);
    if (plan.planning_time_s < 0.0) fail(key::kPlanningTime, "must not be negative");

    const json& segments = member(root, "", key::kSegments);
    expect_array(segments, key::kSegments);
    if (segments.size() > Plan::kMaxSegments)
      fail(key::kSegments, std::to_string(segments.size()) + " segments, more than the " +
                               std::to_string(Plan::kMaxSegments) +
                               " a plan may have (Plan::kMaxSegments)");
    plan.segments.reserve(segments.size());
    double path_length = 0.0;
    for (std::size_t i = 0; i < segments.size(); ++i) {
      const std::string path = indexed(key::kSegments, i);
      plan.segments.push_back(segment_of(segments[i], path));
      const std::vector<Vec2>& points = plan.segments.back().agent_path;
      for (std::size_t k = 1; k < points.size(); ++k) path_length += (points[k] - points[k - 1]).norm();
      if (path_length > Plan::kMaxPathLength)
        fail(member_path(path, key::kAgentPath),
             "the agent path is longer than the " + format_metres(Plan::kMaxPathLength) +
                 " a plan may have (Plan::kMaxPathLength)");
    }

    // pnp_count is derived data written for human readers; a mismatch means the file was edited
    // inconsistently, which must not pass silently.
    if (root.contains(key::kPnpCount)) {
      const std::uint64_t stated = unsigned_of(root[key::kPnpCount], key::kPnpCount);
      if (stated != static_cast<std::uint64_t>(plan.pnp_count()))
        fail(key::kPnpCount, "says " + std::to_string(stated) + " but the plan has " +
                                 std::to_string(plan.pnp_count()) + " transfers");
    }
    return plan;
  }

 private:
  [[noreturn]] void fail(const std::string& field, const std::string& problem) const {
    throw InputError(file_, field, problem);
  }

  void expect_type(bool ok, const json& value, const std::string& path, const char* wanted) const {
    if (!ok) fail(path, std::string("expected ") + wanted + ", got " + value.type_name());
  }
  void expect_object(const json& value, const std::string& path) const {
    expect_type(value.is_object(), value, path.empty() ? "(root)" : path, "an object");
  }
  void expect_array(const json& value, const std::string& path) const {
    expect_type(value.is_array(), value, path, "an array");
  }

  const json& member(const json& object, const std::string& path, const char* name) const {
    const auto it = object.find(name);
    if (it == object.end()) fail(member_path(path, name), "missing");
    return *it;
  }

  void expect_only(const json& object, const std::string& path,
                   std::initializer_list<const char*> allowed) const {
    for (const auto& item : object.items()) {
      bool known = false;
      for (const char* name : allowed) known = known || item.key() == name;
      if (!known) fail(member_path(path, item.key()), "unknown key");
    }
  }

  std::string string_of(const json& value, const std::string& path) const {
    expect_type(value.is_string(), value, path, "a string");
    return value.get<std::string>();
  }

  std::uint64_t unsigned_of(const json& value, const std::string& path) const {
    // The parser stores non-negative integer literals as number_unsigned, negative ones as
    // number_integer (as does a document built in memory from an int), anything with a fraction
    // or exponent as number_float.
    expect_type(value.is_number_integer(), value, path, "a non-negative integer");
    if (!value.is_number_unsigned() && value.get<std::int64_t>() < 0)
      fail(path, "must not be negative");
    return value.get<std::uint64_t>();
  }

  double number_of(const json& value, const std::string& path) const {
    expect_type(value.is_number(), value, path, "a number");
    const double x = value.get<double>();
    // The parser rejects NaN/Inf literals, but a json built in memory may hold them.
    if (!std::isfinite(x)) fail(path, "must be finite");
    if (std::abs(x) > Plan::kMaxCoordinate) fail(path, "absurd magnitude " + value.dump());
    return x;
  }

  Vec2 point_of(const json& value, const std::string& path) const {
    expect_type(value.is_array(), value, path, "an [x, y] array");
    if (value.size() != 2)
      fail(path, "expected 2 coordinates [x, y], got " + std::to_string(value.size()));
    return Vec2(number_of(value[0], indexed(path, 0)), number_of(value[1], indexed(path, 1)));
  }

  Segment segment_of(const json& value, const std::string& path) const {
    expect_object(value, path);
    expect_only(value, path, {key::kKind, key::kObject, key::kOffset, key::kAgentPath});
    Segment segment;
    const std::string kind_path = member_path(path, key::kKind);
    const std::string kind = string_of(member(value, path, key::kKind), kind_path);
    if (kind == kTransit) {
      segment.kind = Segment::Kind::Transit;
      for (const char* name : {key::kObject, key::kOffset})
        if (value.contains(name)) fail(member_path(path, name), "a transit carries no object");
    } else if (kind == kTransfer) {
      segment.kind = Segment::Kind::Transfer;
      const std::string object_path = member_path(path, key::kObject);
      segment.object = string_of(member(value, path, key::kObject), object_path);
      if (segment.object.empty()) fail(object_path, "must name the carried body");
      segment.offset =
          point_of(member(value, path, key::kOffset), member_path(path, key::kOffset));
    } else {
      fail(kind_path,
           "unknown segment kind " + quote(kind) + " (expected \"transit\" or \"transfer\")");
    }

    const std::string agent_path = member_path(path, key::kAgentPath);
    const json& points = member(value, path, key::kAgentPath);
    expect_array(points, agent_path);
    if (points.empty()) fail(agent_path, "must hold at least one point");
    segment.agent_path.reserve(points.size());
    for (std::size_t i = 0; i < points.size(); ++i)
      segment.agent_path.push_back(point_of(points[i], indexed(agent_path, i)));
    return segment;
  }

  std::string file_;
};

json point_to_json(const Vec2& p) {
  if (!p.allFinite()) throw std::invalid_argument("plan_to_json: non-finite coordinate");
  return json::array({p.x(), p.y()});
}

}  // namespace

Plan parse_plan(const nlohmann::json& json, const std::string& file) {
  return PlanReader(file).read(json);
}

Plan load_plan(const std::filesystem::path& file) {
  return parse_plan(read_json_file(file), file.string());
}

nlohmann::json plan_to_json(const Plan& plan) {
  json segments = json::array();
  for (const Segment& segment : plan.segments) {
    json out = json::object();
    if (segment.kind == Segment::Kind::Transit) {
      out[key::kKind] = kTransit;
    } else {
      out[key::kKind] = kTransfer;
      out[key::kObject] = segment.object;
      out[key::kOffset] = point_to_json(segment.offset);
    }
    json path = json::array();
    for (const Vec2& p : segment.agent_path) path.push_back(point_to_json(p));
    out[key::kAgentPath] = std::move(path);
    segments.push_back(std::move(out));
  }
  if (!std::isfinite(plan.planning_time_s))
    throw std::invalid_argument("plan_to_json: non-finite planning time");
  json root = json::object();
  root[key::kFormatVersion] = Plan::kFormatVersion;
  root[key::kTask] = plan.task;
  root[key::kPlanner] = plan.planner;
  root[key::kSeed] = plan.seed;
  root[key::kPlanningTime] = plan.planning_time_s;
  root[key::kPnpCount] = plan.pnp_count();
  root[key::kSegments] = std::move(segments);
  return root;
}

void save_plan(const Plan& plan, const std::filesystem::path& file) {
  // nlohmann writes doubles with the shortest digits that round-trip (Grisu2), and parses
  // them back with correctly rounded strtod: the file reproduces the plan bit for bit.
  write_text_file(file, plan_to_json(plan).dump() + "\n");
}

}  // namespace segman
