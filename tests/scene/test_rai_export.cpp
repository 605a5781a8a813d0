// export-rai: every committed scene written as rai and read back by import_rai is the same scene
// (positions, extents and radii within 1e-12 m, angles within 1e-12 rad), and the hand-built
// planar scene with a turned box, a disc, polygons and a turned goal too.
#include "scene/input_error.hpp"
#include "scene/rai_export.hpp"
#include "scene/rai_import.hpp"
#include "scene/scene_json.hpp"
#include "scene_test_support.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <filesystem>

using namespace segman;

namespace {

constexpr double kClose = 1e-12;

void check_shape(const RoundedBox& a, const RoundedBox& b) {
  CHECK(a.kind == b.kind);
  CHECK((a.center - b.center).norm() <= kClose);
  CHECK((a.size - b.size).norm() <= kClose);
  CHECK(std::abs(a.corner_radius - b.corner_radius) <= kClose);
  CHECK(std::abs(std::remainder(a.angle - b.angle, 2 * std::acos(-1.0))) <= kClose);
  REQUIRE(a.vertices.size() == b.vertices.size());
  for (std::size_t k = 0; k < a.vertices.size(); ++k) CHECK((a.vertices[k] - b.vertices[k]).norm() <= kClose);
}

/// The scene read back from its rai file is `s` (up to rounding, and the obstacles' order).
void check_round_trip(const Scene& s, test::ScratchDir& dir) {
  INFO(s.task);
  const auto file = dir.write(s.task + ".g", scene_to_rai(s, s.task + ".g"));
  RaiImportOptions options;
  options.task = s.task;
  options.paper_name = s.paper_name;
  options.category = s.category;
  const Scene back = import_rai(file, options);
  CHECK((back.arena_min - s.arena_min).norm() <= kClose);
  CHECK((back.arena_max - s.arena_max).norm() <= kClose);
  REQUIRE(back.walls.size() == s.walls.size());
  for (std::size_t w = 0; w < s.walls.size(); ++w) {
    CHECK(back.walls[w].name == s.walls[w].name);
    check_shape(back.walls[w].box, s.walls[w].box);
  }
  CHECK(back.agent.name == s.agent.name);
  CHECK((back.agent.position - s.agent.position).norm() <= kClose);
  CHECK(back.agent.radius == s.agent.radius);
  REQUIRE(back.bodies.size() == s.bodies.size());
  for (std::size_t b = 0; b < s.bodies.size(); ++b) {
    CHECK(back.bodies[b].name == s.bodies[b].name);
    CHECK((back.bodies[b].position - s.bodies[b].position).norm() <= kClose);
    REQUIRE(back.bodies[b].parts.size() == s.bodies[b].parts.size());
    for (std::size_t k = 0; k < s.bodies[b].parts.size(); ++k) {
      CHECK(back.bodies[b].parts[k].name == s.bodies[b].parts[k].name);
      check_shape(back.bodies[b].parts[k].box, s.bodies[b].parts[k].box);
    }
  }
  const std::vector<ObjectGoal> goals = s.object_goals(), back_goals = back.object_goals();
  REQUIRE(back_goals.size() == goals.size());
  for (std::size_t k = 0; k < goals.size(); ++k) {
    CHECK(back_goals[k].object == goals[k].object);
    CHECK(back_goals[k].goal.name == goals[k].goal.name);
    CHECK((back_goals[k].goal.center - goals[k].goal.center).norm() <= kClose);
    CHECK((back_goals[k].goal.size - goals[k].goal.size).norm() <= kClose);
    CHECK(std::abs(back_goals[k].goal.angle - goals[k].goal.angle) <= kClose);
  }
  std::vector<std::string> obstacles = s.movable_obstacles, back_obstacles = back.movable_obstacles;
  std::sort(obstacles.begin(), obstacles.end());
  std::sort(back_obstacles.begin(), back_obstacles.end());
  CHECK(back_obstacles == obstacles);
}

}  // namespace

TEST_CASE("every committed scene round trips through export-rai and import-rai", "[rai][export]") {
  test::ScratchDir dir;
  int checked = 0, unpaired = 0;
  const std::filesystem::path root = SEGMAN_SCENES_DIR;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(root)) {
    if (entry.path().extension() != ".json" || entry.path().filename() == "index.json") continue;
    if (entry.path().parent_path().filename() == "witnesses") continue;  // a suite's witness plans
    const Scene s = load_scene(entry.path());
    if (!s.more_goals.empty()) {
      // Several goal objects pair with their goals only by trailing number in rai files.
      try {
        scene_to_rai(s, "x.g");
      } catch (const InputError& e) {
        CHECK_THAT(e.what(), Catch::Contains("do not end in the same number"));
        ++unpaired;
        continue;
      }
    }
    check_round_trip(s, dir);
    ++checked;
  }
  CHECK(checked >= 15);
  INFO(unpaired << " multi-object scenes refused");
}

TEST_CASE("a planar scene round trips: turned boxes, discs, polygons, a turned goal", "[rai][export][planar]") {
  test::ScratchDir dir;
  check_round_trip(load_scene(test::test_data("scene/planar.json")), dir);
}

TEST_CASE("names rai cannot hold are refused naming the field", "[rai][export]") {
  Scene s = load_scene(test::test_data("scene/minimal.json"));
  s.walls[1].name = "wall b";
  REQUIRE_THROWS_WITH(scene_to_rai(s, "out.g"), Catch::Contains("out.g: walls[1].name: ") &&
                                                    Catch::Contains("cannot be a rai frame name"));
}

TEST_CASE("a frame named as another's joint frame is refused naming the field", "[rai][export]") {
  // The agent and each body sit under a frame <name>Joint (rai_export.hpp): a wall of that name
  // would be read back as that frame.
  Scene s = load_scene(test::test_data("scene/minimal.json"));
  REQUIRE(!s.bodies.empty());
  s.walls[1].name = s.bodies[0].name + "Joint";
  REQUIRE_THROWS_WITH(scene_to_rai(s, "out.g"), Catch::Contains("out.g: bodies[0].name: ") &&
                                                    Catch::Contains("which is the name of another of the scene's frames"));
  // The joint frames themselves: the agent and the bodies under them, at the published scenes'
  // height (the floor's top at z = 0.1, shapes centred at 0.2).
  const std::string text = scene_to_rai(load_scene(test::test_data("scene/minimal.json")), "out.g");
  CHECK_THAT(text, Catch::Contains(s.agent.name + "Joint (world) { Q:[0 0 0.2] }"));
  CHECK_THAT(text, Catch::Contains(s.agent.name + " (" + s.agent.name + "Joint) { shape:ssCylinder"));
  CHECK_THAT(text, Catch::Contains(s.bodies[0].name + " (" + s.bodies[0].name + "Joint) {"));
}
