// world/scene_check.hpp: initial-state overlap checks, on hand-built scenes and on every
// committed scene.
#include "world_test_support.hpp"
#include "scene/input_error.hpp"
#include "scene/scene_json.hpp"
#include "world/scene_check.hpp"
#include "world/world.hpp"

#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <string>

using namespace segman;

namespace {

/// test::shelf_scene() (obj resting on the shelf) with a second box far away, the agent far away
/// too: valid as given.
Scene valid_scene() {
  Scene scene = test::shelf_scene();
  scene.bodies.push_back(test::body("obj1", Vec2(1.0, 1.0), {test::named_box("obj1", Vec2::Zero(), Vec2(0.3, 0.3), 0.02)}));
  scene.agent.position = Vec2(-1.0, -1.0);
  return scene;
}

/// The message check_initial_state throws for `scene`, or "" when it accepts it.
std::string rejection(const Scene& scene) {
  try {
    check_initial_state(scene, "test.json");
  } catch (const InputError& error) {
    return error.what();
  }
  return "";
}

}  // namespace

TEST_CASE("check_initial_state accepts touching shapes", "[world][scene_check]") {
  CHECK(rejection(valid_scene()).empty());
  Scene scene = valid_scene();
  scene.agent.position = Vec2(0.0, 0.6);  // resting on obj: 0.6 - 0.2 = 0.4 = top of obj
  CHECK(rejection(scene).empty());
}

TEST_CASE("check_initial_state names the overlapping body and what it hits", "[world][scene_check]") {
  SECTION("body into a wall") {
    Scene scene = valid_scene();
    scene.bodies[0].position.y() = 0.24;  // 1 cm into the shelf
    const std::string message = rejection(scene);
    CHECK(message.rfind("test.json: bodies[0]: ", 0) == 0);
    CHECK(message.find("'obj'") != std::string::npos);
    CHECK(message.find("wall 'shelf'") != std::string::npos);
    CHECK(message.find("10 mm") != std::string::npos);
  }
  SECTION("body into another body") {
    Scene scene = valid_scene();
    scene.bodies[1].position = Vec2(0.2, 0.25);  // 10 cm into obj
    const std::string message = rejection(scene);
    CHECK(message.rfind("test.json: bodies[0]: ", 0) == 0);
    CHECK(message.find("body 'obj1'") != std::string::npos);
  }
  SECTION("agent into a body") {
    Scene scene = valid_scene();
    scene.agent.position = Vec2(1.0, 1.3);  // disc 0.2 reaching 5 cm into obj1 (top at 1.15)
    const std::string message = rejection(scene);
    CHECK(message.rfind("test.json: agent: ", 0) == 0);
    CHECK(message.find("body 'obj1'") != std::string::npos);
  }
  SECTION("agent into a wall") {
    Scene scene = valid_scene();
    scene.agent.position = Vec2(0.6, 0.0);  // 0.1 inside the shelf's right end
    CHECK(rejection(scene).rfind("test.json: agent: ", 0) == 0);
  }
  SECTION("a compound body names its part") {
    Scene scene = valid_scene();
    scene.bodies[1].parts.push_back(test::named_box("obj1_s1", Vec2(-1.0, -0.8), Vec2(0.3, 0.3)));  // onto obj
    CHECK(rejection(scene).find("(part 'obj1_s1')") != std::string::npos);
  }
}

TEST_CASE("check_initial_state refuses a goal the goal object cannot fit", "[world][scene_check]") {
  Scene scene = valid_scene();
  // obj is 0.3 m wide, the shelf 0.2 m high at y = 0: obj centred 0.25 m above rests on it
  // (clear), 0.24 m above it would sink 1 cm into it.
  scene.goal.center = Vec2(0.0, 0.25);
  CHECK(rejection(scene).empty());
  scene.goal.center = Vec2(0.0, 0.24);
  const std::string message = rejection(scene);
  CHECK(message.rfind("test.json: goal: ", 0) == 0);
  CHECK(message.find("goal object 'obj' does not fit at its goal 'goal'") != std::string::npos);
  CHECK(message.find("wall 'shelf' by 10 mm") != std::string::npos);
  // Another body at the goal is no reason: it can be moved away.
  scene.goal.center = Vec2(1.0, 1.0);  // where obj1 is
  CHECK(rejection(scene).empty());
  // In a multi-object scene the second goal is named by its place in goal_objects.
  scene.more_goals.push_back({"obj1", Goal{"goal1", Vec2(0.0, -0.24), Vec2(0.2, 0.2)}});
  CHECK(rejection(scene).rfind("test.json: goal_objects[1].goal: ", 0) == 0);  // obj at (1, 1) fits
}

TEST_CASE("check_initial_state tolerance is 1e-6 m", "[world][scene_check]") {
  Scene scene = valid_scene();
  scene.bodies[0].position.y() = 0.25 - 1e-5;
  CHECK_FALSE(rejection(scene).empty());
  scene.bodies[0].position.y() = 0.25 - 1e-7;
  CHECK(rejection(scene).empty());
}

TEST_CASE("check_initial_state refuses more bodies than a BodyMask holds", "[world][scene_check]") {
  Scene scene = test::empty_scene();
  for (int i = 0; i <= kMaxBodies; ++i) {
    const std::string name = std::to_string(i);
    scene.bodies.push_back(test::body(name, Vec2(-1.9 + 0.05 * i, 1.9), {test::named_box(name, Vec2::Zero(), Vec2(0.01, 0.01))}));
  }
  CHECK(rejection(scene).rfind("test.json: bodies: ", 0) == 0);
}

TEST_CASE("every committed scene is collision-free in its initial state", "[world][scene_check]") {
  int scenes = 0;
  for (const auto& entry : std::filesystem::directory_iterator(SEGMAN_SCENES_DIR)) {
    if (entry.path().extension() != ".json" || entry.path().filename() == "index.json") continue;
    CAPTURE(entry.path().string());
    CHECK_NOTHROW(load_task_scene(entry.path()));
    // And at rest: a Box2D step pushes nothing (the release stability test).
    const Scene scene = load_scene(entry.path());
    CHECK(World(scene).release_motion(scene.initial_configuration()) < 1e-6);
    ++scenes;
  }
  CHECK(scenes == 15);
}

TEST_CASE("load_task_scene rejects an overlapping scene file with the field named", "[world][scene_check]") {
  Scene scene = load_scene(std::filesystem::path(SEGMAN_SCENES_DIR) / "corner.json");
  const int obj = scene.goal_object_index();
  scene.agent.position = scene.bodies[obj].position;  // the agent inside the goal object
  const auto file = std::filesystem::temp_directory_path() / "segman-world-test-overlap.json";
  save_scene(scene, file);
  try {
    load_task_scene(file);
    FAIL("load_task_scene accepted an overlapping scene");
  } catch (const InputError& error) {
    CHECK(std::string(error.what()).rfind(file.string() + ": agent: ", 0) == 0);
  }
  std::filesystem::remove(file);
}
