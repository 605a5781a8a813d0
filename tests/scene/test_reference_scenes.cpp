// The committed scenes/*.json against the reference geometry: tests/data/resolved/*.json holds
// every frame of the 15 reference scenes resolved to world coordinates by the reference library
// (rai) itself. Each committed scene must match it body by body to 1e-9 m, and must be exactly
// what import_rai makes of the reference .g files (copied to tests/data/rai-reference/).
#include "scene/rai_import.hpp"
#include "scene/scene_json.hpp"
#include "scene_test_support.hpp"

#include <catch2/catch.hpp>

#include <map>
#include <set>

using namespace segman;
using nlohmann::json;

namespace {

constexpr double kTolerance = 1e-9;

std::vector<std::filesystem::path> resolved_files() {
  std::vector<std::filesystem::path> files;
  for (const auto& entry : std::filesystem::directory_iterator(test::test_data("resolved")))
    if (entry.path().extension() == ".json") files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  return files;
}

Vec2 xy(const json& v) { return Vec2(v[0].get<double>(), v[1].get<double>()); }

/// The corner radius rai gives a shape: ssBox's 4th size entry, 0 for a plain box.
double corner_radius(const json& frame) {
  return frame["shape"] == "ssBox" ? frame["size"][3].get<double>() : 0.0;
}

bool collides(const json& frame) { return frame["contact"].get<int>() != 0; }

void check_close(const Vec2& actual, const Vec2& expected, const std::string& what) {
  INFO(what << ": scene (" << actual.x() << ", " << actual.y() << ") reference ("
            << expected.x() << ", " << expected.y() << ")");
  CHECK((actual - expected).cwiseAbs().maxCoeff() <= kTolerance);
}

void check_close(double actual, double expected, const std::string& what) {
  INFO(what << ": scene " << actual << " reference " << expected);
  CHECK(std::abs(actual - expected) <= kTolerance);
}

const NamedBox* find_named(const std::vector<NamedBox>& boxes, const std::string& name) {
  for (const auto& b : boxes)
    if (b.name == name) return &b;
  return nullptr;
}

void compare_with_reference(const Scene& scene, const json& ref) {
  CHECK(scene.task == ref["task"]);
  CHECK(scene.paper_name == ref["paper_name"]);
  CHECK(scene.category == ref["category"]);
  CHECK(scene.goal_object == ref["goal_object"]);
  CHECK(scene.movable_obstacles == ref["movable_obstacles"].get<std::vector<std::string>>());

  const std::string agent = ref["agent"], goal = ref["goal_frame"];
  std::size_t wall_count = 0;
  std::map<std::string, std::vector<json>> body_frames;  // root_movable -> its contact frames
  std::map<std::string, json> by_name;
  for (const auto& frame : ref["frames"]) {
    const std::string name = frame["name"];
    by_name[name] = frame;
    if (name == "floor") {
      check_close(scene.arena_min, xy(frame["position"]) - xy(frame["size"]) / 2, "arena min");
      check_close(scene.arena_max, xy(frame["position"]) + xy(frame["size"]) / 2, "arena max");
    } else if (name == agent) {
      check_close(scene.agent.position, xy(frame["position"]), "agent position");
      check_close(scene.agent.radius, frame["size"][1].get<double>(), "agent radius");
      CHECK(scene.agent.name == agent);
    } else if (name == goal) {
      check_close(scene.goal.center, xy(frame["position"]), "goal centre");
      check_close(scene.goal.size, xy(frame["size"]), "goal size");
      check_close(scene.goal.center, xy(ref["goal_position"]), "goal_position");
    } else if (!collides(frame)) {
      continue;  // goal_visible, goalLarge, sub-goal markers: not geometry
    } else if (frame["root_movable"].is_null()) {
      ++wall_count;
      const NamedBox* wall = find_named(scene.walls, name);
      INFO("wall " << name);
      REQUIRE(wall);
      check_close(wall->box.center, xy(frame["position"]), name + " centre");
      check_close(wall->box.size, xy(frame["size"]), name + " size");
      check_close(wall->box.corner_radius, corner_radius(frame), name + " corner radius");
    } else {
      body_frames[frame["root_movable"].get<std::string>()].push_back(frame);
    }
  }
  CHECK(scene.walls.size() == wall_count);

  CHECK(scene.bodies.size() == body_frames.size());
  for (const auto& [body_name, frames] : body_frames) {
    INFO("body " << body_name);
    const int index = scene.body_index(body_name);
    REQUIRE(index >= 0);
    const Body& body = scene.bodies[index];
    check_close(body.position, xy(by_name.at(body_name)["position"]), body_name + " position");
    CHECK(body.parts.size() == frames.size());
    for (const auto& frame : frames) {
      const std::string part_name = frame["name"];
      const NamedBox* part = find_named(body.parts, part_name);
      INFO("part " << part_name);
      REQUIRE(part);
      const RoundedBox world = part_at(*part, body.position);
      check_close(world.center, xy(frame["position"]), part_name + " world centre");
      check_close(world.size, xy(frame["size"]), part_name + " size");
      check_close(world.corner_radius, corner_radius(frame), part_name + " corner radius");
    }
  }
}

}  // namespace

TEST_CASE("the reference data covers the 15 tasks of Table I", "[scene][reference]") {
  CHECK(resolved_files().size() == 15);
}

TEST_CASE("every committed scene matches the resolved reference geometry body by body",
          "[scene][reference]") {
  for (const auto& file : resolved_files()) {
    const json ref = json::parse(test::read_text(file));
    const std::string task = ref["task"];
    INFO("task " << task);
    compare_with_reference(load_scene(test::committed_scene(task)), ref);
  }
}

TEST_CASE("Lock's compound obstacle has its two child boxes as parts", "[scene][reference]") {
  const Scene lock = load_scene(test::committed_scene("lock"));
  const Body& obj1 = lock.bodies[lock.body_index("obj1")];
  REQUIRE(obj1.parts.size() == 3);
  CHECK(obj1.parts[1].name == "obj1_s1");
  CHECK(obj1.parts[1].box.center.isApprox(Vec2(0.6, 0.7), 1e-12));  // Q:[.6 0.7 0] in lock.g
  CHECK(obj1.parts[2].name == "obj1_s2");
  CHECK(obj1.parts[2].box.center.isApprox(Vec2(0.6, 0.5), 1e-12));
}

TEST_CASE("every committed scene is exactly import_rai's output for the reference .g file",
          "[scene][reference][rai]") {
  for (const auto& file : resolved_files()) {
    const std::string task = file.stem().string();
    INFO("task " << task);
    const auto committed = test::committed_scene(task);
    const Scene expected = load_scene(committed);
    RaiImportOptions options;
    options.task = expected.task;
    options.paper_name = expected.paper_name;
    options.category = expected.category;
    options.obstacles = expected.movable_obstacles;
    const Scene imported =
        import_rai(test::test_data("rai-reference/" + task + "/" + task + ".g"), options);
    CHECK(scene_to_text(imported) == test::read_text(committed));
  }
}

TEST_CASE("PCG 2's reference test script names an obstacle obj2 that the scene lacks",
          "[scene][reference][rai]") {
  RaiImportOptions options;
  options.obstacles = {"obj1", "obj2"};
  REQUIRE_THROWS_WITH(import_rai(test::test_data("rai-reference/pcg-2/pcg-2.g"), options),
                      Catch::Contains("pcg-2.g: ") && Catch::Contains("'obj2'"));
}
