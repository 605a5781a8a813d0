// JSON plan format: exact round trip and the InputError of every kind of malformed file.
#include "corner_plans.hpp"
#include "manipulation_plan/plan_json.hpp"
#include "scene/input_error.hpp"

#include <catch2/catch.hpp>

#include <cstring>
#include <fstream>
#include <limits>
#include <sstream>

using namespace segman;
using nlohmann::json;

namespace {

/// A scratch file under the system temp directory, removed at scope exit.
struct TempFile {
  explicit TempFile(const std::string& name)
      : path(std::filesystem::temp_directory_path() / ("segman_plan_test_" + name)) {}
  ~TempFile() { std::filesystem::remove(path); }
  void write(const std::string& text) const { std::ofstream(path, std::ios::binary) << text; }
  std::string read() const {
    std::ostringstream out;
    out << std::ifstream(path, std::ios::binary).rdbuf();
    return out.str();
  }
  std::filesystem::path path;
};

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

void check_identical(const Plan& a, const Plan& b) {
  CHECK(a.task == b.task);
  CHECK(a.planner == b.planner);
  CHECK(a.seed == b.seed);
  CHECK(same_bits(a.planning_time_s, b.planning_time_s));
  REQUIRE(a.segments.size() == b.segments.size());
  for (std::size_t s = 0; s < a.segments.size(); ++s) {
    const Segment& x = a.segments[s];
    const Segment& y = b.segments[s];
    CHECK(x.kind == y.kind);
    CHECK(x.object == y.object);
    CHECK(same_bits(x.offset.x(), y.offset.x()));
    CHECK(same_bits(x.offset.y(), y.offset.y()));
    REQUIRE(x.agent_path.size() == y.agent_path.size());
    for (std::size_t i = 0; i < x.agent_path.size(); ++i) {
      CHECK(same_bits(x.agent_path[i].x(), y.agent_path[i].x()));
      CHECK(same_bits(x.agent_path[i].y(), y.agent_path[i].y()));
    }
  }
}

/// The plan JSON with doubles that have no short decimal form.
Plan awkward_plan() {
  Plan plan = test::valid_corner_plan();
  plan.seed = std::numeric_limits<std::uint64_t>::max();
  plan.planning_time_s = 0.1 + 0.2;  // 0.30000000000000004
  plan.segments[0].agent_path.push_back(Vec2(1.0 / 3.0, -0.0));
  plan.segments[0].agent_path.push_back(Vec2(std::nextafter(1.6, 2.0), 5e-324));
  plan.segments[1].offset = Vec2(std::sqrt(2.0) * 0.25, -1e-17);
  return plan;
}

/// parse_plan on `document` must throw InputError whose message is exactly `expected`.
void check_rejected(const json& document, const std::string& expected) {
  INFO(document.dump());
  try {
    parse_plan(document, "plan.json");
    FAIL("accepted: " << document.dump());
  } catch (const InputError& e) {
    CHECK(std::string(e.what()) == expected);
  }
}

}  // namespace

TEST_CASE("plan_to_json writes the documented fields", "[plan][json]") {
  const json j = plan_to_json(test::valid_corner_plan());
  CHECK(j["format_version"] == 1);
  CHECK(j["task"] == "corner");
  CHECK(j["planner"] == "hand");
  CHECK(j["seed"] == 7);
  CHECK(j["pnp_count"] == 2);
  CHECK_FALSE(j.contains("valid"));  // validity is recomputed, never stored
  REQUIRE(j["segments"].size() == 4);
  CHECK(j["segments"][0] == json::parse(R"({"kind":"transit",
                                           "agent_path":[[0.0,0.0],[1.6,-1.0],[1.6,-1.25]]})"));
  CHECK(j["segments"][1] == json::parse(R"({"kind":"transfer","object":"obj","offset":[0.0,-0.35],
                                           "agent_path":[[1.6,-1.25],[0.0,0.35]]})"));
}

TEST_CASE("save_plan/load_plan round-trip every double bit for bit", "[plan][json]") {
  const Plan plan = awkward_plan();
  const TempFile file("roundtrip.json");
  save_plan(plan, file.path);
  const std::string text = file.read();
  // Compact: one line of JSON and its newline.
  CHECK(text.find('\n') == text.size() - 1);
  CHECK_NOTHROW(json::parse(text));

  const Plan loaded = load_plan(file.path);
  check_identical(plan, loaded);
  CHECK(std::signbit(loaded.segments[0].agent_path[3].y()));  // -0.0 survives

  // And in memory, without a file.
  check_identical(plan, parse_plan(plan_to_json(plan), "memory"));
}

TEST_CASE("plan_to_json refuses non-finite values it could not read back", "[plan][json]") {
  Plan plan = test::valid_corner_plan();
  plan.segments[2].agent_path[1].x() = std::numeric_limits<double>::quiet_NaN();
  CHECK_THROWS_AS(plan_to_json(plan), std::invalid_argument);
}

TEST_CASE("malformed plan documents are InputErrors naming file and field", "[plan][json]") {
  const json good = plan_to_json(test::valid_corner_plan());
  REQUIRE_NOTHROW(parse_plan(good, "plan.json"));

  const auto with = [&](auto&& edit) {
    json j = good;
    edit(j);
    return j;
  };
  check_rejected(json::array(), "plan.json: (root): expected an object, got array");
  check_rejected(with([](json& j) { j.erase("segments"); }), "plan.json: segments: missing");
  check_rejected(with([](json& j) { j.erase("task"); }), "plan.json: task: missing");
  check_rejected(with([](json& j) { j["format_version"] = 2; }),
                 "plan.json: format_version: unsupported format_version 2 (expected 1)");
  check_rejected(with([](json& j) { j["seed"] = "7"; }),
                 "plan.json: seed: expected a non-negative integer, got string");
  check_rejected(with([](json& j) { j["seed"] = -1; }), "plan.json: seed: must not be negative");
  check_rejected(with([](json& j) { j["seed"] = 1.5; }),
                 "plan.json: seed: expected a non-negative integer, got number");
  check_rejected(with([](json& j) { j["planning_time_s"] = -0.5; }),
                 "plan.json: planning_time_s: must not be negative");
  check_rejected(with([](json& j) { j["valid"] = true; }), "plan.json: valid: unknown key");
  check_rejected(with([](json& j) { j["pnp_count"] = 3; }),
                 "plan.json: pnp_count: says 3 but the plan has 2 transfers");
  check_rejected(with([](json& j) { j["segments"] = json::object(); }),
                 "plan.json: segments: expected an array, got object");
  check_rejected(with([](json& j) { j["segments"][1] = 5; }),
                 "plan.json: segments[1]: expected an object, got number");
  check_rejected(with([](json& j) { j["segments"][2]["agent_path"] = json::array(); }),
                 "plan.json: segments[2].agent_path: must hold at least one point");
  check_rejected(with([](json& j) { j["segments"][2].erase("agent_path"); }),
                 "plan.json: segments[2].agent_path: missing");
  check_rejected(with([](json& j) { j["segments"][0]["kind"] = "teleport"; }),
                 "plan.json: segments[0].kind: unknown segment kind 'teleport' (expected "
                 "\"transit\" or \"transfer\")");
  check_rejected(with([](json& j) { j["segments"][0]["kind"] = 1; }),
                 "plan.json: segments[0].kind: expected a string, got number");
  check_rejected(with([](json& j) { j["segments"][1].erase("object"); }),
                 "plan.json: segments[1].object: missing");
  check_rejected(with([](json& j) { j["segments"][1]["object"] = ""; }),
                 "plan.json: segments[1].object: must name the carried body");
  check_rejected(with([](json& j) { j["segments"][3].erase("offset"); }),
                 "plan.json: segments[3].offset: missing");
  check_rejected(with([](json& j) { j["segments"][0]["object"] = "obj"; }),
                 "plan.json: segments[0].object: a transit carries no object");
  check_rejected(with([](json& j) { j["segments"][0]["agent_pth"] = json::array(); }),
                 "plan.json: segments[0].agent_pth: unknown key");
  check_rejected(with([](json& j) { j["segments"][0]["agent_path"][1] = {1.0, 2.0, 3.0}; }),
                 "plan.json: segments[0].agent_path[1]: expected 2 coordinates [x, y], got 3");
  check_rejected(with([](json& j) { j["segments"][0]["agent_path"][1][0] = "1.6"; }),
                 "plan.json: segments[0].agent_path[1][0]: expected a number, got string");
  check_rejected(with([](json& j) { j["segments"][3]["offset"][1] = nullptr; }),
                 "plan.json: segments[3].offset[1]: expected a number, got null");
  check_rejected(with([](json& j) { j["segments"][0]["agent_path"][2][1] = 1e7; }),
                 "plan.json: segments[0].agent_path[2][1]: absurd magnitude 10000000.0");
  // JSON text cannot spell NaN/Inf, but a document built in memory can hold them.
  check_rejected(with([](json& j) {
                   j["segments"][0]["agent_path"][0][0] = std::numeric_limits<double>::quiet_NaN();
                 }),
                 "plan.json: segments[0].agent_path[0][0]: must be finite");
  check_rejected(with([](json& j) {
                   j["segments"][1]["offset"][0] = std::numeric_limits<double>::infinity();
                 }),
                 "plan.json: segments[1].offset[0]: must be finite");
}

TEST_CASE("the segment and path length caps of a plan", "[plan][json][limits]") {
  json plan = plan_to_json(test::valid_corner_plan());
  plan.erase("pnp_count");
  const json stay = {{"kind", "transit"}, {"agent_path", {{0.0, 0.0}}}};
  plan["segments"] = json::array();
  for (std::size_t i = 0; i < Plan::kMaxSegments; ++i) plan["segments"].push_back(stay);
  CHECK(parse_plan(plan, "plan.json").segments.size() == Plan::kMaxSegments);
  plan["segments"].push_back(stay);
  check_rejected(plan, "plan.json: segments: 100001 segments, more than the 100000 a plan may "
                       "have (Plan::kMaxSegments)");

  // 10 km exactly passes; a millimetre more, in the second segment, is named there.
  plan["segments"] = {{{"kind", "transit"}, {"agent_path", {{0.0, 0.0}, {0.0, 6000.0}}}},
                      {{"kind", "transit"}, {"agent_path", {{0.0, 6000.0}, {0.0, 2000.0}}}}};
  CHECK_NOTHROW(parse_plan(plan, "plan.json"));
  plan["segments"][1]["agent_path"][1][1] = 1999.999;
  check_rejected(plan, "plan.json: segments[1].agent_path: the agent path is longer than the "
                       "10000 m a plan may have (Plan::kMaxPathLength)");
}

TEST_CASE("unreadable or non-JSON plan files are InputErrors naming the file", "[plan][json]") {
  const TempFile file("malformed.json");
  const std::string name = file.path.string();
  const auto message_of = [&](const std::string& text) {
    file.write(text);
    try {
      load_plan(file.path);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  const std::string not_json = name + ": not valid JSON: ";
  CHECK_THAT(message_of("{ not json"), Catch::StartsWith(not_json));
  CHECK_THAT(message_of(""), Catch::StartsWith(not_json));
  CHECK_THAT(message_of("NaN"), Catch::StartsWith(not_json));
  CHECK_THAT(message_of(R"({"seed": 1e400})"), Catch::StartsWith(not_json));  // overflows to Inf
  // A truncated file: the valid plan cut in the middle.
  const std::string whole = plan_to_json(test::valid_corner_plan()).dump();
  CHECK_THAT(message_of(whole.substr(0, whole.size() / 2)), Catch::StartsWith(not_json));
  CHECK(message_of(whole) == "accepted");
  // One line, so the CLI's single-line error contract holds.
  CHECK(message_of("{\n\"a\":\n").find('\n') == std::string::npos);

  const std::filesystem::path missing = file.path.string() + ".does-not-exist";
  CHECK_THROWS_WITH(load_plan(missing), missing.string() + ": no such file");
  const std::filesystem::path directory = std::filesystem::temp_directory_path();
  CHECK_THROWS_WITH(load_plan(directory), directory.string() + ": not a regular file");
}
