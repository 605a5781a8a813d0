// Scene format 4: shape angles, discs, convex polygons and turned goal regions; scenes that need
// none of them still written in their old version; the transform to a turned, mirrored or moved
// copy of the same puzzle.
#include "scene/input_error.hpp"
#include "scene/scene_json.hpp"
#include "scene/scene_transform.hpp"
#include "scene/scene_validation.hpp"
#include "scene_test_support.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

using namespace segman;
using Catch::Matchers::Contains;

namespace {

const double kPi = std::acos(-1.0);

Scene planar() { return load_scene(test::test_data("scene/planar.json")); }

/// Twice the signed area of a polygon (positive: counter-clockwise).
double twice_area(const std::vector<Vec2>& v) {
  double a = 0.0;
  for (std::size_t k = 0; k < v.size(); ++k) {
    const Vec2& p = v[k];
    const Vec2& q = v[(k + 1) % v.size()];
    a += p.x() * q.y() - p.y() * q.x();
  }
  return a;
}

bool near(const Vec2& a, const Vec2& b, double tolerance = 1e-12) { return (a - b).norm() <= tolerance; }

}  // namespace

TEST_CASE("format 4 reads turned boxes, discs, polygons and a turned goal", "[scene][json][planar]") {
  const Scene s = planar();
  REQUIRE(s.walls.size() == 4);
  CHECK(s.walls[0].box.kind == ShapeKind::Box);
  CHECK(s.walls[0].box.angle == 0.5);
  CHECK(is_axis_aligned(s.walls[1].box));
  CHECK(s.walls[2].box.kind == ShapeKind::Disc);
  CHECK(s.walls[2].box.corner_radius == 0.1);
  CHECK(s.walls[2].box.size == Vec2(0.2, 0.2));  // a disc is a box whose core is a point
  CHECK(s.walls[3].box.kind == ShapeKind::Polygon);
  CHECK(s.walls[3].box.vertices.size() == 3);
  CHECK(s.walls[3].box.corner_radius == 0.01);
  CHECK(s.walls[3].box.angle == -0.25);
  const Body& obj = s.bodies.at(s.goal_object_index());
  CHECK(obj.parts[0].box.kind == ShapeKind::Polygon);
  CHECK(obj.parts[0].box.corner_radius == 0.0);  // skin_radius omitted: 0
  CHECK(s.bodies[1].parts[1].box.angle == 0.3);
  CHECK(s.goal.angle == Approx(kPi / 4));
}

TEST_CASE("format 4 round trips exactly and only scenes that need it are written in it",
          "[scene][json][planar]") {
  const Scene s = planar();
  const nlohmann::json j = scene_to_json(s);
  CHECK(j["format_version"] == 4);
  CHECK(parse_scene(j, "planar.json").walls == s.walls);
  const Scene back = parse_scene(j, "planar.json");
  CHECK(scene_to_text(back) == scene_to_text(s));
  CHECK(j["walls"][2].contains("radius"));
  CHECK_FALSE(j["walls"][2].contains("size"));
  CHECK_FALSE(j["walls"][1].contains("angle"));  // angle 0 is not written
  CHECK_FALSE(j["walls"][1].contains("shape"));  // nor the default shape

  // The hand-written version-1 scene stays version 1, byte for byte.
  const Scene minimal = load_scene(test::test_data("scene/minimal.json"));
  CHECK(scene_to_json(minimal)["format_version"] == 1);
  CHECK(scene_to_text(minimal) == test::read_text(test::test_data("scene/minimal.json")));
  // One turned part is enough to need version 4.
  Scene turned = minimal;
  turned.bodies[1].parts[0].box.angle = 0.1;
  CHECK(scene_to_json(turned)["format_version"] == 4);
  Scene turned_goal = minimal;
  turned_goal.goal.angle = 0.1;
  CHECK(scene_to_json(turned_goal)["format_version"] == 4);
}

TEST_CASE("NaN and infinite angles are rejected naming the field", "[scene][json][planar][malformed]") {
  nlohmann::json j = scene_to_json(planar());
  j["walls"][0]["angle"] = std::numeric_limits<double>::quiet_NaN();
  REQUIRE_THROWS_WITH(parse_scene(j, "nan.json"),
                      Contains("nan.json: walls[0].angle: ") && Contains("angle is not a finite number"));
  j = scene_to_json(planar());
  j["bodies"][1]["parts"][1]["angle"] = -std::numeric_limits<double>::infinity();
  REQUIRE_THROWS_WITH(parse_scene(j, "inf.json"),
                      Contains("inf.json: bodies[1].parts[1].angle: ") && Contains("not a finite number"));
  j = scene_to_json(planar());
  j["goal_objects"][0]["goal"]["angle"] = std::numeric_limits<double>::infinity();
  REQUIRE_THROWS_WITH(parse_scene(j, "inf.json"), Contains("inf.json: goal.angle: "));
}

TEST_CASE("turned goal regions of a multi-object scene may not overlap", "[scene][planar]") {
  // Two 0.2 x 0.2 goals 0.27 apart along x: apart as axis-aligned boxes (0.27 > 0.1 + 0.1), but
  // turned by 45 degrees each reaches 0.1 sqrt 2 = 0.1414 along x from its centre.
  Scene s = load_scene(test::test_data("scene/two-objects.json"));
  REQUIRE(s.more_goals.size() == 1);
  Goal& a = s.goal;
  Goal& b = s.more_goals[0].goal;
  b.center = a.center + Vec2(0.27, 0.0);
  b.size = a.size = Vec2(0.2, 0.2);
  validate_scene(s, "two.json");  // axis-aligned: 0.27 > 0.2, apart
  a.angle = b.angle = kPi / 4;     // diamonds: 0.27 < 2 * 0.1414, they overlap
  REQUIRE_THROWS_WITH(validate_scene(s, "two.json"), Contains("overlaps the goal"));
  b.center = a.center + Vec2(0.29, 0.0);  // 0.29 > 0.2828: apart again
  validate_scene(s, "two.json");
}

TEST_CASE("transform turns, mirrors and moves every shape; polygons stay counter-clockwise",
          "[scene][transform][planar]") {
  const Scene s = planar();
  const Vec2 pivot = 0.5 * (s.arena_min + s.arena_max);

  SECTION("a turn by 30 degrees about the arena's centre") {
    const Scene t = transform_scene(s, PlaneTransform{30.0, false, Vec2::Zero()});
    validate_scene(t, "turned.json");
    CHECK(t.task == "planar-rot30");
    const double c = std::cos(kPi / 6), n = std::sin(kPi / 6);
    const Vec2 d = s.agent.position - pivot;
    CHECK(near(t.agent.position, pivot + Vec2(c * d.x() - n * d.y(), n * d.x() + c * d.y())));
    CHECK(t.walls[0].box.angle == Approx(0.5 + kPi / 6));
    CHECK(t.walls[1].box.angle == Approx(kPi / 6));  // an axis-aligned wall turned
    CHECK(t.goal.angle == Approx(kPi / 4 + kPi / 6));
    // The arena: the bounding box of the turned square [-1, 1]^2, half side cos 30 + sin 30.
    CHECK(t.arena_max.x() == Approx(c + n));
    // Distances between shapes are kept: the body offsets turn with the bodies.
    const Vec2 offset = s.bodies[1].parts[1].box.center;
    CHECK(near(t.bodies[1].parts[1].box.center, Vec2(c * offset.x() - n * offset.y(), n * offset.x() + c * offset.y())));
  }
  SECTION("a quarter turn keeps axis-aligned boxes axis-aligned, extents swapped, exactly") {
    const Scene t = transform_scene(s, PlaneTransform{90.0, false, Vec2::Zero()});
    CHECK(t.walls[1].box.angle == 0.0);
    CHECK(t.walls[1].box.size == Vec2(s.walls[1].box.size.y(), s.walls[1].box.size.x()));
    CHECK(t.walls[1].box.center == Vec2(-s.walls[1].box.center.y(), s.walls[1].box.center.x()));
    // Four quarter turns give the scene back exactly.
    Scene back = s;
    for (int k = 0; k < 4; ++k) back = transform_scene(back, PlaneTransform{90.0, false, Vec2::Zero()});
    for (std::size_t w = 1; w < s.walls.size(); ++w) CHECK(back.walls[w].box.center == s.walls[w].box.center);
    CHECK(back.walls[1] == s.walls[1]);
    CHECK(back.walls[0].box.angle == Approx(0.5));
    CHECK(back.agent.position == s.agent.position);
  }
  SECTION("a mirror reverses the polygons' vertex order so that they stay counter-clockwise") {
    const Scene t = transform_scene(s, PlaneTransform{0.0, true, Vec2::Zero()});
    validate_scene(t, "mirrored.json");  // would reject a clockwise polygon
    const RoundedBox& wedge = t.walls[3].box;
    CHECK(twice_area(wedge.vertices) > 0.0);
    CHECK(wedge.angle == Approx(0.25));
    // The mirrored wedge's world vertices are the original ones with x negated (same set).
    const std::vector<Vec2> before = core_vertices(s.walls[3].box), after = core_vertices(wedge);
    for (const Vec2& v : before) {
      bool found = false;
      for (const Vec2& w : after) found = found || near(w, Vec2(-v.x(), v.y()), 1e-12);
      CHECK(found);
    }
    // Twice mirrored: the same scene.
    const Scene twice = transform_scene(t, PlaneTransform{0.0, true, Vec2::Zero()});
    CHECK(twice.walls[3].box.vertices == s.walls[3].box.vertices);
  }
  SECTION("a shift moves the arena with everything") {
    const Scene t = transform_scene(s, PlaneTransform{0.0, false, Vec2(3.0, -1.0)});
    CHECK(t.arena_min == s.arena_min + Vec2(3.0, -1.0));
    CHECK(t.bodies[0].position == s.bodies[0].position + Vec2(3.0, -1.0));
    CHECK(t.bodies[0].parts[0].box.center == s.bodies[0].parts[0].box.center);
    CHECK(t.source == s.source + "; transform --shift 3,-1");
  }
}
