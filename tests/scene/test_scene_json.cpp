// The JSON scene format: reading the hand-written scene, exact round trips, and every malformed
// input of tests/data/malformed/cases.json rejected with a one-line message naming file and field.
#include "scene/input_error.hpp"
#include "scene/scene_json.hpp"
#include "scene_test_support.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

using namespace segman;
using Catch::Matchers::Contains;

namespace {

const char* const kTasks[] = {"maze-easy", "maze", "wall-easy", "wall", "o-room",
                              "corner", "pcg-1", "pcg-2", "two-blocks", "four-blocks",
                              "wall-hard", "slot", "multi-block", "pcg-1-hard", "lock"};

nlohmann::json minimal_json() {
  return nlohmann::json::parse(test::read_text(test::test_data("scene/minimal.json")));
}

}  // namespace

TEST_CASE("load_scene reads every field of the hand-written scene", "[scene][json]") {
  const Scene s = load_scene(test::test_data("scene/minimal.json"));
  CHECK(s.task == "minimal");
  CHECK(s.paper_name == "Minimal");
  CHECK(s.category == "with-obstacle");
  CHECK(s.source == "hand-written test scene");
  CHECK(s.arena_min == Vec2(-1.0, -1.0));
  CHECK(s.arena_max == Vec2(1.0, 1.0));
  REQUIRE(s.walls.size() == 2);
  CHECK(s.walls[1].name == "wall_b");
  CHECK(s.walls[1].box.center == Vec2(0.95, 0.0));
  CHECK(s.walls[1].box.size == Vec2(0.1, 2.0));
  CHECK(s.walls[1].box.corner_radius == 0.0);
  CHECK(s.agent.name == "ego");
  CHECK(s.agent.position == Vec2(-0.5, -0.5));
  CHECK(s.agent.radius == 0.15);
  REQUIRE(s.bodies.size() == 2);
  const Body& lock = s.bodies[1];
  CHECK(lock.name == "obj1");
  CHECK(lock.position == Vec2(-0.5, 0.3));
  REQUIRE(lock.parts.size() == 2);
  CHECK(lock.parts[1].name == "obj1_s1");
  CHECK(lock.parts[1].box.center == Vec2(0.15, 0.15));
  CHECK(lock.parts[1].box.size == Vec2(0.2, 0.1));
  CHECK(lock.parts[1].box.corner_radius == 0.05);  // exactly half the 0.1 extent: allowed
  CHECK(s.goal_object == "obj");
  CHECK(s.movable_obstacles == std::vector<std::string>{"obj1"});
  CHECK(s.goal.name == "goal");
  CHECK(s.goal.center == Vec2(0.5, 0.5));
  CHECK(s.goal.size == Vec2(0.2, 0.2));
}

TEST_CASE("save_scene's text is stable: loading and saving reproduces the file byte for byte",
          "[scene][json]") {
  const auto minimal = test::test_data("scene/minimal.json");
  CHECK(scene_to_text(load_scene(minimal)) == test::read_text(minimal));
  for (const char* task : kTasks) {
    INFO(task);
    const auto path = test::committed_scene(task);
    CHECK(scene_to_text(load_scene(path)) == test::read_text(path));
  }
}

TEST_CASE("parse_scene(scene_to_json(s)) reproduces s exactly, awkward doubles included",
          "[scene][json]") {
  Scene s = load_scene(test::test_data("scene/minimal.json"));
  s.agent.position = Vec2(0.1 + 0.2, -0.0);        // 0.30000000000000004 and a negative zero
  s.bodies[1].position = Vec2(-0.5, 1.0 / 3.0);    // no short decimal form
  s.walls[0].box.corner_radius = 5e-324;           // the smallest subnormal
  const Scene back = parse_scene(scene_to_json(s), "round-trip");
  CHECK(back.agent.position.x() == 0.1 + 0.2);
  CHECK(std::signbit(back.agent.position.y()));
  CHECK(back.bodies[1].position.y() == 1.0 / 3.0);
  CHECK(back.walls[0].box.corner_radius == 5e-324);
  CHECK(scene_to_json(back) == scene_to_json(s));

  test::ScratchDir dir;
  const auto file = dir.path() / "saved.json";
  save_scene(s, file);
  const Scene loaded = load_scene(file);
  CHECK(scene_to_json(loaded) == scene_to_json(s));
  CHECK(test::read_text(file) == scene_to_text(loaded));
}

TEST_CASE("scene_to_json writes the documented keys", "[scene][json]") {
  const nlohmann::json j = scene_to_json(load_scene(test::test_data("scene/minimal.json")));
  CHECK(j["format_version"] == 1);
  CHECK(j["units"] == "m");
  CHECK(j["bodies"][1]["parts"][1]["center"] == nlohmann::json::array({0.15, 0.15}));
  CHECK(j["arena"]["max"] == nlohmann::json::array({1.0, 1.0}));
  CHECK(j.size() == 13);
}

TEST_CASE("a version-3 scene lists several goal objects, each with its own goal",
          "[scene][json][multi]") {
  const Scene s = load_scene(test::test_data("scene/two-objects.json"));
  CHECK(s.goal_object == "obj");
  CHECK(s.goal.name == "goal");
  REQUIRE(s.more_goals.size() == 1);
  CHECK(s.more_goals[0].object == "obj2");
  CHECK(s.more_goals[0].goal.name == "goal2");
  CHECK(s.more_goals[0].goal.center == Vec2(0.0, -0.6));
  const auto all = s.object_goals();
  REQUIRE(all.size() == 2);
  CHECK(all[0].object == "obj");
  CHECK(all[1].object == "obj2");
  CHECK(goal_path(s, 1) == "goal_objects[1].goal");
  CHECK(goal_object_path(s, 0) == "goal_objects[0].object");

  // Written back as version 3 with the list, and read back the same.
  const nlohmann::json j = scene_to_json(s);
  CHECK(j["format_version"] == 3);
  CHECK_FALSE(j.contains("goal_object"));
  CHECK_FALSE(j.contains("goal"));
  REQUIRE(j["goal_objects"].size() == 2);
  CHECK(j["goal_objects"][1]["object"] == "obj2");
  const Scene back = parse_scene(j, "round-trip");
  CHECK(scene_to_json(back) == j);
  CHECK(scene_to_text(parse_scene(nlohmann::json::parse(scene_to_text(s)), "again")) ==
        scene_to_text(s));

  // The single-object scene it came from still loads and is written as version 1, unchanged.
  const Scene one = load_scene(test::test_data("scene/minimal.json"));
  CHECK(one.more_goals.empty());
  CHECK(one.object_goals().size() == 1);
  CHECK(scene_to_json(one)["format_version"] == 1);
  CHECK(goal_path(one, 0) == "goal");
}

TEST_CASE("every malformed scene file is rejected naming the file and the field",
          "[scene][json][malformed]") {
  const auto dir = test::test_data("malformed");
  const auto cases = nlohmann::json::parse(test::read_text(dir / "cases.json"))["cases"];
  REQUIRE(cases.size() >= 40);
  for (const auto& c : cases) {
    const std::string file = c["file"], field = c["field"], problem = c["problem"];
    INFO(file);
    try {
      load_scene(dir / file);
      FAIL("accepted " << file);
    } catch (const InputError& e) {
      const std::string what = e.what();
      INFO(what);
      CHECK_THAT(what, Contains((dir / file).string() + ": "));
      if (!field.empty()) CHECK_THAT(what, Contains(": " + field + ": "));
      CHECK_THAT(what, Contains(problem));
      CHECK(what.find('\n') == std::string::npos);
    }
  }
}

TEST_CASE("NaN and infinity (only expressible in a parsed document) are rejected by field",
          "[scene][json][malformed]") {
  nlohmann::json j = minimal_json();
  j["agent"]["position"][0] = std::numeric_limits<double>::quiet_NaN();
  REQUIRE_THROWS_WITH(parse_scene(j, "nan.json"),
                      Contains("nan.json: agent.position: ") && Contains("not a finite number"));
  j = minimal_json();
  j["walls"][0]["size"][1] = std::numeric_limits<double>::infinity();
  REQUIRE_THROWS_WITH(parse_scene(j, "inf.json"),
                      Contains("inf.json: walls[0].size: ") && Contains("not a finite number"));
}

TEST_CASE("load_scene reports unreadable paths and save_scene unwritable ones", "[scene][json]") {
  REQUIRE_THROWS_WITH(load_scene("/nonexistent/scene.json"),
                      Contains("/nonexistent/scene.json: ") && Contains("no such file"));
  REQUIRE_THROWS_WITH(load_scene(test::test_data("malformed")), Contains("not a regular file"));
  const Scene s = load_scene(test::test_data("scene/minimal.json"));
  REQUIRE_THROWS_AS(save_scene(s, "/nonexistent/dir/scene.json"), InputError);
}

TEST_CASE("the scene example in docs/formats.md is the hand-written test scene, verbatim",
          "[scene][json]") {
  const std::string doc = test::read_text(std::filesystem::path(SEGMAN_SCENES_DIR).parent_path() / "docs" / "formats.md");
  const std::string open = "```json\n";
  const auto begin = doc.find(open);
  REQUIRE(begin != std::string::npos);
  const auto end = doc.find("```\n", begin + open.size());
  REQUIRE(end != std::string::npos);
  CHECK(doc.substr(begin + open.size(), end - begin - open.size()) ==
        test::read_text(test::test_data("scene/minimal.json")));
}
