// The JSON Schemas of docs/schema/ against the committed files, with a real JSON Schema validator
// (the Python package jsonschema, through tools/check-json-schema.py): every scene and plan the
// readers accept is valid for its schema, and the malformed fixtures whose fault is one of
// structure (an unknown key, a missing field, a type, a range, a version) are refused by it too.
#include "bench_process.hpp"

#include "manipulation_plan/plan_json.hpp"
#include "scene/input_error.hpp"
#include "scene/scene_json.hpp"

#include <catch2/catch.hpp>

#include <cstdio>
#include <map>
#include <memory>
#include <set>

using namespace segman::benchmark::testing;

namespace {

/// The verdict of tools/check-json-schema.py for each file ("ok", "invalid ...", "unreadable
/// ..."); empty with `skipped` set when python3 or jsonschema is missing.
std::map<std::string, std::string> schema_verdicts(const std::string& schema,
                                                   const std::vector<std::string>& files,
                                                   std::string& skipped) {
  std::map<std::string, std::string> verdicts;
  if (std::system("python3 -c 'import sys' >/dev/null 2>&1") != 0) {
    skipped = "SKIPPED: python3 is not installed";
    return verdicts;
  }
  std::string command = "python3 tools/check-json-schema.py " + schema;
  for (const auto& f : files) command += " '" + f + "'";
  std::unique_ptr<FILE, int (*)(FILE*)> pipe(::popen(command.c_str(), "r"), ::pclose);
  REQUIRE(pipe);
  char buffer[4096];
  while (std::fgets(buffer, sizeof buffer, pipe.get())) {
    std::string line(buffer);
    if (!line.empty() && line.back() == '\n') line.pop_back();
    if (line.rfind("SKIPPED: ", 0) == 0) {
      skipped = line;
      return {};
    }
    const auto space = line.find(' ');
    const auto colon = line.find(": ", space);
    const std::string file = line.substr(space + 1, colon == std::string::npos ? std::string::npos : colon - space - 1);
    verdicts[file] = line;
  }
  return verdicts;
}

std::vector<std::string> json_files(const std::vector<std::string>& folders) {
  std::vector<std::string> files;
  for (const auto& folder : folders)
    for (const auto& entry : fs::recursive_directory_iterator(folder))
      if (entry.is_regular_file() && entry.path().extension() == ".json" &&
          entry.path().filename() != "index.json")
        files.push_back(entry.path().string());
  std::sort(files.begin(), files.end());
  return files;
}

template <typename Load>
bool accepted(const std::string& file, Load load) {
  try {
    load(file);
    return true;
  } catch (const segman::InputError&) {
    return false;
  }
}

}  // namespace

TEST_CASE("json schema: every scene the reader accepts is valid, structural faults are not", "[benchmark][schema]") {
  const auto files = json_files({"scenes", "tests/data"});
  std::vector<std::string> scenes, refused;
  for (const auto& f : files) {
    if (accepted(f, [](const std::string& p) { return segman::load_scene(p); })) scenes.push_back(f);
    else if (f.find("tests/data/malformed/") == 0) refused.push_back(f);
  }
  REQUIRE(scenes.size() >= 335);  // the 15 tasks and the generated suites, the test scenes besides
  std::vector<std::string> all = scenes;
  all.insert(all.end(), refused.begin(), refused.end());
  std::string skipped;
  const auto verdicts = schema_verdicts("docs/schema/scene.schema.json", all, skipped);
  if (!skipped.empty()) {
    std::puts(skipped.c_str());
    return;
  }
  for (const auto& f : scenes) {
    INFO(f);
    REQUIRE(verdicts.count(f));
    CHECK(verdicts.at(f) == "ok " + f);
  }
  // What the reader alone refuses: rules a schema cannot state (uniqueness across lists, references
  // to bodies, geometry against the arena, a corner radius against its box's extents, a polygon's
  // geometry).
  const std::set<std::string> beyond_schema{
      "agent-outside-arena", "body-outside-arena", "corner-radius-too-large", "duplicate-agent-name",
      "duplicate-body-and-wall-name", "duplicate-part-name", "duplicate-wall-name", "goal-object-listed-twice",
      "goal-outside-arena", "goal-without-object", "inverted-arena", "obstacle-is-goal-object",
      "obstacle-is-second-goal-object", "two-objects-one-goal", "unknown-goal-object", "unknown-obstacle",
      "wall-outside-arena",
      // format 4: a polygon's order, convexity, distinct vertices and area, and a turned
      // shape's exact extents against the arena
      "polygon-clockwise", "polygon-nonconvex", "polygon-repeated-vertex", "polygon-self-intersecting",
      "polygon-zero-area", "turned-goal-outside-arena", "turned-wall-outside-arena"};
  int refused_by_schema = 0;
  for (const auto& f : refused) {
    INFO(f);
    REQUIRE(verdicts.count(f));
    if (beyond_schema.count(fs::path(f).stem().string())) {
      CHECK(verdicts.at(f) == "ok " + f);
    } else {
      CHECK(verdicts.at(f).rfind("ok ", 0) != 0);
      ++refused_by_schema;
    }
  }
  CHECK(refused_by_schema >= 35);
}

TEST_CASE("json schema: every plan the reader accepts is valid, a malformed one is not", "[benchmark][schema]") {
  // Beyond the schema: the reader's bounds on nesting depth, segment count and path length (and
  // the 100,001 segments would take the Python validator half a minute).
  const std::set<std::string> beyond_schema{"plan-segments-100001", "plan-path-too-long", "plan-depth-33"};
  std::vector<std::string> plans, refused;
  for (const auto& f : json_files({"tests/data"})) {
    if (accepted(f, [](const std::string& p) { return segman::load_plan(p); })) plans.push_back(f);
    else if (fs::path(f).filename().string().rfind("plan-", 0) == 0 &&
             !beyond_schema.count(fs::path(f).stem().string()))
      refused.push_back(f);
  }
  REQUIRE(plans.size() >= 20);
  std::vector<std::string> all = plans;
  all.insert(all.end(), refused.begin(), refused.end());
  std::string skipped;
  const auto verdicts = schema_verdicts("docs/schema/plan.schema.json", all, skipped);
  if (!skipped.empty()) {
    std::puts(skipped.c_str());
    return;
  }
  for (const auto& f : plans) {
    INFO(f);
    REQUIRE(verdicts.count(f));
    CHECK(verdicts.at(f) == "ok " + f);
  }
  for (const auto& f : refused) {
    INFO(f);
    REQUIRE(verdicts.count(f));
    CHECK(verdicts.at(f).rfind("ok ", 0) != 0);
  }
}
