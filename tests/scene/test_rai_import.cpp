// The rai importer's mapping to the 2D scene: the fixture tests/data/rai/syntax.g (expected
// values worked out by hand from its frames) and the inputs it must refuse, naming the frame.
#include "scene/input_error.hpp"
#include "scene/rai_import.hpp"
#include "scene_test_support.hpp"

#include <catch2/catch.hpp>

using namespace segman;
using Catch::Matchers::Contains;

namespace {

constexpr double kTolerance = 1e-12;

const NamedBox& wall(const Scene& s, const std::string& name) {
  for (const auto& w : s.walls)
    if (w.name == name) return w;
  FAIL("no wall " << name);
  throw;  // unreachable
}

void check_box(const RoundedBox& box, Vec2 center, Vec2 size, double r) {
  CHECK((box.center - center).cwiseAbs().maxCoeff() <= kTolerance);
  CHECK((box.size - size).cwiseAbs().maxCoeff() <= kTolerance);
  CHECK(box.corner_radius == Approx(r).margin(kTolerance));
}

/// A small valid scene around `extra` frames: base.g's 2 m arena, the agent, obj and the goal.
std::string scene_with(const std::string& extra) {
  return "Include: <" + test::test_data("rai/base.g").string() + ">\n" +
         "egoJoint (world) { Q:[0 0 0.1] }\n"
         "ego (egoJoint) { shape:ssCylinder, Q:[-0.5 -0.5 0], size:[.2 .1 .02], joint:transXY, "
         "contact:1 }\n"
         "obj (world) { shape:ssBox, Q:[0.5 -0.5 0.1], size:[.2 .2 .2 .02], joint:rigid, "
         "contact:1 }\n"
         "goal (floor) { shape:ssBox, Q:[0.5 0.5 0], size:[.2 .2 .1 .005], contact:0 }\n" +
         extra;
}

Scene import_text(const std::string& extra, const RaiImportOptions& options = {}) {
  test::ScratchDir dir;
  return import_rai(dir.write("scene.g", scene_with(extra)), options);
}

}  // namespace

TEST_CASE("the fixture's frames map to walls, agent, bodies and goal as worked out by hand",
          "[rai][import]") {
  RaiImportOptions options;
  options.obstacles = {"lock", "turned_body"};
  options.paper_name = "Syntax";
  const Scene s = import_rai(test::test_data("rai/syntax.g"), options);

  CHECK(s.task == "syntax");  // the file's stem
  CHECK(s.paper_name == "Syntax");
  CHECK(s.category == "with-obstacle");  // obstacles were given
  CHECK(s.source == "rai syntax.g");
  CHECK(s.arena_min == Vec2(-1, -1));
  CHECK(s.arena_max == Vec2(1, 1));

  // File order; decoration (contact 0), the marker, the camera and the floor are not walls.
  std::vector<std::string> names;
  for (const auto& w : s.walls) names.push_back(w.name);
  CHECK(names == std::vector<std::string>{"outwall_s", "outwall_n", "outwall_w", "outwall_e",
                                          "wall_t", "wall_box", "wall_turned", "pillar",
                                          "extra_block"});
  check_box(wall(s, "outwall_w").box, {-0.95, 0}, {0.1, 2}, 0.04);
  check_box(wall(s, "wall_t").box, {0.3, 0.5}, {0.6, 0.1}, 0.02);        // world_offset + t()
  check_box(wall(s, "wall_box").box, {-0.5, 0.5}, {0.1, 0.3}, 0.0);      // type:, box: r = 0
  check_box(wall(s, "wall_turned").box, {0.75, 0.5}, {0.1, 0.4}, 0.02);  // d(90): extents swap
  check_box(wall(s, "pillar").box, {0, -0.6}, {0.1, 0.1}, 0.05);         // disc of radius 0.05
  check_box(wall(s, "extra_block").box, {0.7, 0.1}, {0.1, 0.1}, 0.01);   // X absolute

  CHECK(s.agent.name == "ego");
  CHECK(s.agent.position == Vec2(-0.5, -0.5));
  CHECK(s.agent.radius == 0.12);  // ssCylinder size [height radius corner]

  REQUIRE(s.bodies.size() == 3);
  CHECK(s.bodies[0].name == "obj");
  CHECK(s.bodies[0].position == Vec2(0.5, -0.5));
  REQUIRE(s.bodies[0].parts.size() == 1);
  check_box(s.bodies[0].parts[0].box, {0, 0}, {0.2, 0.2}, 0.02);

  const Body& lock = s.bodies[1];
  CHECK(lock.name == "lock");
  CHECK(lock.position == Vec2(-0.4, 0.0));
  REQUIRE(lock.parts.size() == 2);  // lock_paint has no contact
  CHECK(lock.parts[1].name == "lock_arm");
  CHECK(lock.parts[1].box.center == Vec2(0.15, 0.15));  // exactly Q, not a difference of sums
  check_box(lock.parts[1].box, {0.15, 0.15}, {0.2, 0.1}, 0.02);

  const Body& turned = s.bodies[2];
  CHECK(turned.name == "turned_body");
  CHECK((turned.position - Vec2(0.2, -0.2)).norm() <= kTolerance);
  REQUIRE(turned.parts.size() == 2);
  check_box(turned.parts[0].box, {0, 0}, {0.1, 0.3}, 0.0);       // -90 degrees: swapped
  check_box(turned.parts[1].box, {0, -0.2}, {0.05, 0.1}, 0.0);   // offset (0.2, 0) turned

  CHECK(s.goal_object == "obj");
  CHECK(s.movable_obstacles == std::vector<std::string>{"lock", "turned_body"});
  CHECK(s.goal.name == "goal");
  CHECK(s.goal.center == Vec2(-0.75, 0));
  CHECK(s.goal.size == Vec2(0.2, 0.2));
}

TEST_CASE("import options choose the frames and the category defaults from the obstacles",
          "[rai][import]") {
  const Scene plain = import_text("");
  CHECK(plain.category == "no-obstacle");
  CHECK(plain.task == "scene");
  CHECK(plain.paper_name == "scene");

  RaiImportOptions options;
  options.agent = "robot";
  options.object = "box";
  options.goal = "target";
  test::ScratchDir dir;
  const auto file = dir.write(
      "renamed.g",
      "Include: <" + test::test_data("rai/base.g").string() + ">\n" +
          "robot (world) { shape:cylinder, Q:[0 0 0.1], size:[.2 .15], contact:1 }\n"
          "box (world) { shape:box, Q:[0 -0.5 0.1], size:[.1 .1 .1], joint:rigid, contact:1 }\n"
          "target (world) { shape:box, Q:[-0.5 0.5 0], size:[.3 .2 .1] }\n");
  const Scene renamed = import_rai(file, options);
  CHECK(renamed.agent.name == "robot");
  CHECK(renamed.agent.position == Vec2(0, 0));
  CHECK(renamed.agent.radius == 0.15);  // cylinder size [height radius]
  CHECK(renamed.walls.size() == 4);     // the agent needs no joint to be kept out of the walls
  CHECK(renamed.goal_object == "box");
  CHECK(renamed.goal.center == Vec2(-0.5, 0.5));
  CHECK(renamed.goal.size == Vec2(0.3, 0.2));
}

TEST_CASE("rotations out of the plane are errors naming the frame", "[rai][import][rotation]") {
  REQUIRE_THROWS_WITH(
      import_text("tilted (world) { shape:ssBox, Q:\"t(0 0.2 0.1) d(10 1 0 0)\", "
                  "size:[.1 .1 .1 .01], contact:1 }\n"),
      Contains("scene.g: frame 'tilted': is rotated out of the plane"));
  // A tilted parent tilts its children.
  REQUIRE_THROWS_WITH(
      import_text("tilt (world) { Q:\"d(90 0 1 0)\" }\n"
                  "block (tilt) { shape:box, Q:[0 0.2 0], size:[.1 .1 .1], contact:1 }\n"),
      Contains("frame 'block': is rotated out of the plane"));
}

TEST_CASE("boxes turned about z by any angle keep it, however rai writes the turn",
          "[rai][import][rotation][planar]") {
  const double kPi = std::acos(-1.0);
  const Scene s = import_text(
      "spun (world) { shape:ssBox, Q:\"t(0 0.2 0.1) d(30 0 0 1)\", size:[.1 .1 .1 .01], joint:rigid, contact:1 }\n"
      // The same 30 degrees as a quaternion [x y z qw qx qy qz], through a parent turned by 10.
      "parent (world) { Q:\"d(10 0 0 1)\" }\n"
      "quat (parent) { shape:box, Q:[0.5 0.5 0.1 0.98480775301 0 0 0.17364817766], size:[.2 .1 .1], contact:1 }\n"
      "goal2 (world) { shape:box, Q:\"d(45 0 0 1)\", size:[.1 .1 .1] }\n",
      [] { RaiImportOptions o; o.goal = "goal2"; return o; }());
  CHECK(s.bodies.at(s.body_index("spun")).parts[0].box.angle == Approx(kPi / 6));
  CHECK(wall(s, "quat").box.angle == Approx(kPi / 6));  // 20 degrees + 10 of the parent
  CHECK(wall(s, "quat").box.size == Vec2(0.2, 0.1));
  CHECK(s.goal.angle == Approx(kPi / 4));
}

TEST_CASE("a world turned by 30 degrees turns the whole scene, arena included", "[rai][import][rotation][planar]") {
  const double kPi = std::acos(-1.0);
  // base.g's frames hang from `world` (at X:[0 0 .1]); the same file with `world` turned by 30
  // degrees about z, as the quaternion [cos 15, 0, 0, sin 15], turns everything about the origin.
  test::ScratchDir dir;
  std::string base = test::read_text(test::test_data("rai/base.g"));
  const std::string plain_world = "world { X:[0 0 .1] }";
  REQUIRE(base.find(plain_world) != std::string::npos);
  const auto scene_text = [&](const std::string& world) {
    std::string text = base;
    text.replace(text.find(plain_world), plain_world.size(), world);
    const std::string rest = scene_with("");
    return text + rest.substr(rest.find('\n') + 1);  // scene_with's frames without its Include
  };
  const Scene plain = import_rai(dir.write("plain.g", scene_text(plain_world)), {});
  const Scene turned =
      import_rai(dir.write("turned.g", scene_text("world { X:[0 0 .1 0.96592582628 0 0 0.2588190451] }")), {});
  REQUIRE(turned.walls.size() == plain.walls.size());
  const double c = std::cos(kPi / 6), n = std::sin(kPi / 6);
  const auto turn = [&](const Vec2& p) { return Vec2(c * p.x() - n * p.y(), n * p.x() + c * p.y()); };
  for (std::size_t w = 0; w < plain.walls.size(); ++w) {
    CHECK((turned.walls[w].box.center - turn(plain.walls[w].box.center)).norm() < 1e-9);
    CHECK(turned.walls[w].box.angle == Approx(kPi / 6));
  }
  CHECK((turned.agent.position - turn(plain.agent.position)).norm() < 1e-9);
  CHECK((turned.goal.center - turn(plain.goal.center)).norm() < 1e-9);
  CHECK(turned.arena_max.x() > plain.arena_max.x());  // the bounding box of the turned floor
}

TEST_CASE("rotations that are harmless are accepted", "[rai][import][rotation]") {
  const Scene s = import_text(
      "pole (world) { shape:ssCylinder, Q:\"t(0 0.3 0.1) d(37 0 0 1)\", size:[.2 .05 .01], "
      "contact:1 }\n"
      "flipped (world) { shape:box, Q:\"t(-0.3 0.3 0.1) d(180 0 0 1)\", size:[.2 .1 .1], "
      "contact:1 }\n"
      "camera (world) { Q:\"t(0 0 16) d(180 1 0 0)\", shape:camera }\n"
      "seen (camera) { shape:box, size:[.1 .1 .1] }\n");  // no contact: not geometry
  check_box(wall(s, "pole").box, {0, 0.3}, {0.1, 0.1}, 0.05);
  check_box(wall(s, "flipped").box, {-0.3, 0.3}, {0.2, 0.1}, 0.0);  // 180 degrees: no swap
  CHECK(s.walls.size() == 6);
}

TEST_CASE("shapes and joints the 2D world cannot represent are errors naming the frame",
          "[rai][import]") {
  REQUIRE_THROWS_WITH(import_text("ball (world) { shape:sphere, Q:[0 0.3 0.1], size:[.1], "
                                  "contact:1 }\n"),
                      Contains("frame 'ball': shape 'sphere' is not supported"));
  REQUIRE_THROWS_WITH(import_text("door (world) { shape:box, Q:[0 0.3 0.1], size:[.1 .1 .1], "
                                  "joint:hingeZ, contact:1 }\n"),
                      Contains("frame 'door': joint 'hingeZ' is not supported"));
  REQUIRE_THROWS_WITH(import_text("thin (world) { shape:ssBox, Q:[0 0.3 0.1], size:[.1 .1 .1], "
                                  "contact:1 }\n"),
                      Contains("frame 'thin': ssBox size needs [sx sy sz r], got 3 numbers"));
  REQUIRE_THROWS_WITH(import_text("hand (ego) { shape:box, Q:[0.2 0 0], size:[.1 .1 .1], "
                                  "contact:1 }\n"),
                      Contains("frame 'hand': is a contact shape attached to the agent"));
  // Not geometry, so not an error: a sphere without contact, a hinge carrying no contact shape.
  CHECK_NOTHROW(import_text("halo (world) { shape:sphere, size:[.1] }\n"
                            "hinge (world) { joint:hingeZ }\n"));
}

TEST_CASE("frames named by the options must exist and have the right kind", "[rai][import]") {
  RaiImportOptions options;
  options.agent = "robot";
  REQUIRE_THROWS_WITH(import_text("", options),
                      Contains("scene.g: agent: no frame named 'robot' (choose it with --agent)"));
  options = {};
  options.goal = "target";
  REQUIRE_THROWS_WITH(import_text("", options), Contains("goal: no frame named 'target'"));
  options = {};
  options.object = "box";
  REQUIRE_THROWS_WITH(import_text("", options),
                      Contains("goal object: no frame named 'box' (--object)"));
  options = {};
  options.object = "outwall_s";
  REQUIRE_THROWS_WITH(import_text("", options),
                      Contains("frame 'outwall_s': is not a movable body"));
  options = {};
  options.obstacles = {"obj2"};
  REQUIRE_THROWS_WITH(import_text("", options),
                      Contains("movable obstacle: no frame named 'obj2' (--obstacles)"));
  options = {};
  options.goal = "ego";
  REQUIRE_THROWS_WITH(import_text("", options),
                      Contains("frame 'ego': the goal must be an ssBox or box"));
  options = {};
  options.floor = "egoJoint";
  REQUIRE_THROWS_WITH(import_text("", options),
                      Contains("frame 'egoJoint': the floor must be an ssBox or box, has shape "
                               "''"));
  options = {};
  options.agent = "obj";
  REQUIRE_THROWS_WITH(import_text("", options),
                      Contains("frame 'obj': the agent must be an ssCylinder or cylinder"));
}

TEST_CASE("the imported scene passes the scene rules", "[rai][import]") {
  REQUIRE_THROWS_WITH(import_text("far (world) { shape:box, Q:[3 0 0.1], size:[.1 .1 .1], "
                                  "contact:1 }\n"),
                      Contains("scene.g: walls[4]: wall 'far'") && Contains("outside the arena"));
  RaiImportOptions options;
  options.obstacles = {"obj"};
  REQUIRE_THROWS_WITH(import_text("", options), Contains("is the goal object"));
  REQUIRE_THROWS_WITH(import_text("flat (world) { shape:box, Q:[0 0.3 0.1], size:[.1 0 .1], "
                                  "contact:1 }\n"),
                      Contains("walls[4].size") && Contains("must be positive"));
}

TEST_CASE("without options the roles come from the markers rai scene files carry",
          "[rai][import][markers]") {
  // As procedurally generated rai scenes write them: the agent `logical: { agent }`, the goal
  // object `movable_go`, the obstacles `movable_o`, the goal `goal`; none named ego, obj or goal.
  test::ScratchDir dir;
  const std::string base = "Include: <" + test::test_data("rai/base.g").string() + ">\n";
  const std::string frames =
      "robot (world) { shape:cylinder, Q:[0 0 0.1], size:[.2 .15], contact:1, "
      "logical: { agent } }\n"
      "obj1 (world) { shape:box, Q:[0 -0.5 0.1], size:[.1 .1 .1], joint:rigid, contact:1, "
      "movable_go }\n"
      "obj2 (world) { shape:box, Q:[0.5 -0.5 0.1], size:[.1 .1 .1], joint:rigid, contact:1, "
      "movable_o }\n"
      "obj3 (world) { shape:box, Q:[-0.5 -0.5 0.1], size:[.1 .1 .1], joint:rigid, contact:1, "
      "movable_o }\n"
      "goal1 (world) { shape:box, Q:[-0.5 0.5 0], size:[.3 .2 .1], goal }\n";
  const Scene s = import_rai(dir.write("marked.g", base + frames), RaiImportOptions{});
  CHECK(s.agent.name == "robot");
  CHECK(s.goal_object == "obj1");
  CHECK(s.movable_obstacles == std::vector<std::string>{"obj2", "obj3"});
  CHECK(s.category == "with-obstacle");
  CHECK(s.goal.center == Vec2(-0.5, 0.5));
  CHECK(s.goal.size == Vec2(0.3, 0.2));

  // Options still win over markers.
  RaiImportOptions options;
  options.object = "obj2";
  options.obstacles = {"obj3"};
  const Scene chosen = import_rai(dir.write("marked.g", base + frames), options);
  CHECK(chosen.goal_object == "obj2");
  CHECK(chosen.movable_obstacles == std::vector<std::string>{"obj3"});

  // Two goal objects marked: the file must say which, in one line naming both and the option.
  const auto twice = dir.write(
      "twice.g", base + frames +
                     "obj4 (world) { shape:box, Q:[0.5 0.5 0.1], size:[.1 .1 .1], joint:rigid, "
                     "contact:1, movable_go }\n");
  REQUIRE_THROWS_WITH(import_rai(twice, RaiImportOptions{}),
                      Catch::Contains("twice.g") && Catch::Contains("'obj1' and 'obj4'") &&
                          Catch::Contains("--object") && !Catch::Contains("\n"));

  // ... unless each has its goal, numbered alike: a multi-object scene, obj1 first (file order).
  const auto paired = dir.write(
      "paired.g", base + frames +
                      "obj4 (world) { shape:box, Q:[0.5 0.5 0.1], size:[.1 .1 .1], joint:rigid, "
                      "contact:1, movable_go }\n"
                      "goal4 (world) { shape:box, Q:[-0.5 0 0], size:[.2 .2 .1], goal }\n");
  const Scene two = import_rai(paired, RaiImportOptions{});
  CHECK(two.goal_object == "obj1");
  CHECK(two.goal.name == "goal1");
  REQUIRE(two.more_goals.size() == 1);
  CHECK(two.more_goals[0].object == "obj4");
  CHECK(two.more_goals[0].goal.name == "goal4");
  CHECK(two.more_goals[0].goal.center == Vec2(-0.5, 0.0));
  CHECK(two.movable_obstacles == std::vector<std::string>{"obj2", "obj3"});
  CHECK(two.walls.size() == s.walls.size());  // neither goal frame became a wall
}
