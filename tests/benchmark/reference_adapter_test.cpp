// The conversion of the published SeGMan's trajectory into a plan (tools/reference/fs_to_plan.py),
// without the reference installed: on a trajectory recorded from a real run on Corner
// (tests/data/reference/corner-trajectory.json, the agent's and the object's rows of its 152
// states), and on hand-built ones.
#include "bench_process.hpp"

#include <nlohmann/json.hpp>

#include <catch2/catch.hpp>

#include <sys/wait.h>

#include <array>
#include <cstdlib>
#include <fstream>

using namespace segman::benchmark::testing;

namespace {

const std::string kConvert = "python3 tools/reference/fs_to_plan.py";

struct Converted {
  int exit_code;
  std::string out, err;
};

Converted convert(const fs::path& trajectory, const fs::path& plan, const TempDir& tmp) {
  const fs::path out = tmp / "convert.out", err = tmp / "convert.err";
  const std::string command = kConvert + " --trajectory '" + trajectory.string() + "' --plan-out '" +
                              plan.string() + "' >'" + out.string() + "' 2>'" + err.string() + "'";
  const int status = std::system(command.c_str());
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, read_text(out), read_text(err)};
}

bool python_missing() {
  if (std::system("python3 -c 'import sys' >/dev/null 2>&1") == 0) return false;
  std::puts("SKIPPED: python3 is not installed (the adapter's conversion is a Python script)");
  return true;
}

/// A trajectory of the agent `ego` and the bodies `obj`, `obj1` through the given (x, y) states.
nlohmann::json trajectory(const std::vector<std::array<double, 6>>& xy) {
  nlohmann::json states = nlohmann::json::array();
  for (const auto& s : xy)
    states.push_back({{s[0], s[1], 0.1, 1, 0, 0, 0}, {s[2], s[3], 0.1, 1, 0, 0, 0}, {s[4], s[5], 0.1, 1, 0, 0, 0}});
  return {{"task", "corner"}, {"seed", 0},        {"planning_time_s", 0.1},       {"frames", {"ego", "obj", "obj1"}},
          {"agent", "ego"},   {"bodies", {"obj", "obj1"}}, {"states", states}};
}

}  // namespace

TEST_CASE("reference adapter: a recorded Corner trajectory becomes the plan it describes, which the validator judges",
          "[benchmark][external][reference]") {
  if (python_missing()) return;
  TempDir tmp;
  const fs::path plan = tmp / "plan.json";
  const Converted c = convert("tests/data/reference/corner-trajectory.json", plan, tmp);
  INFO(c.err);
  REQUIRE(c.exit_code == 0);
  const auto json = nlohmann::json::parse(read_text(plan));
  // By hand from the recorded states (the object's position changes at states 91-111 and
  // 131-151): the agent walks to the object (states 0-91), carries it (91-111), walks to another
  // side of it (111-131) and carries it to the goal (131-151). The object's sub-micrometre nudges
  // at the two grasps (0.67 um at state 91, 0.04 um at 131, while the agent still moves 3.7 and
  // 6.6 mm) are not carries.
  std::vector<std::string> kinds;
  for (const auto& s : json["segments"]) kinds.push_back(s["kind"]);
  CHECK(kinds == std::vector<std::string>{"transit", "transfer", "transit", "transfer"});
  CHECK(json["pnp_count"] == 2);
  CHECK(json["task"] == "corner");
  CHECK(json["segments"][1]["object"] == "obj");
  CHECK(json["segments"][1]["agent_path"].size() == 21);  // states 91 to 111
  CHECK(json["segments"][3]["agent_path"].size() == 21);  // states 131 to 151
  CHECK_THAT(c.out, Catch::StartsWith("151 steps -> 2 transits, 2 transfers"));
  // The runner's validator, as for any planner's plan: the reference's agent, rai's 16-sided
  // model of the disc, comes into the object deeper than the 1 mm tolerance while approaching it.
  const BenchResult v = run_bench({"validate", "--scene", "corner", "--plan", plan.string()}, tmp.path());
  INFO(v.out << v.err);
  CHECK(v.exit_code == 1);
  CHECK_THAT(v.out + v.err, Catch::Contains("segment 0 waypoint 77") && Catch::Contains("agent penetrates body 'obj'"));
}

TEST_CASE("reference adapter: trajectories that are not rigid carries are refused with the reason",
          "[benchmark][external][reference]") {
  if (python_missing()) return;
  TempDir tmp;
  const fs::path file = tmp / "t.json", plan = tmp / "plan.json";
  // The agent at the object's side pushes it: the object moves 5 cm while the agent moves 10 cm.
  std::ofstream(file) << trajectory({{0, 0, 0.35, 0, 1, 1}, {0.1, 0, 0.40, 0, 1, 1}}).dump();
  Converted c = convert(file, plan, tmp);
  CHECK(c.exit_code == 1);
  CHECK_THAT(c.err, Catch::Contains("moves obj 50.0 mm away from where rigid carries put it (state 1)"));
  // Two bodies moving with the agent in one step.
  std::ofstream(file) << trajectory({{0, 0, 0.35, 0, 1, 1}, {0.1, 0, 0.45, 0, 1.1, 1}}).dump();
  c = convert(file, plan, tmp);
  CHECK(c.exit_code == 1);
  CHECK_THAT(c.err, Catch::Contains("step 1 moves obj, obj1 with the agent: two bodies carried at once"));
  // A carry, a pause, a carry: one transfer (the pause moves nothing); then a walk away.
  std::ofstream(file) << trajectory({{0, 0, 0.35, 0, 1, 1},
                                     {0.1, 0, 0.45, 0, 1, 1},
                                     {0.1, 0, 0.45, 0, 1, 1},
                                     {0.2, 0, 0.55, 0, 1, 1},
                                     {0.2, 0.3, 0.55, 0, 1, 1}})
                             .dump();
  c = convert(file, plan, tmp);
  INFO(c.err);
  REQUIRE(c.exit_code == 0);
  const auto json = nlohmann::json::parse(read_text(plan));
  REQUIRE(json["segments"].size() == 2);
  CHECK(json["segments"][0]["kind"] == "transfer");
  CHECK(json["segments"][0]["offset"] == nlohmann::json::array({0.35, 0.0}));
  CHECK(json["segments"][0]["agent_path"] == nlohmann::json::parse("[[0, 0], [0.1, 0], [0.2, 0]]"));
  CHECK(json["segments"][1]["kind"] == "transit");
  CHECK(json["segments"][1]["agent_path"] == nlohmann::json::parse("[[0.2, 0], [0.2, 0.3]]"));
}
