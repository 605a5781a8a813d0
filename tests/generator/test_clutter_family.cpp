// The clutter family: deterministic continuous scenes whose witness plan the validator accepts,
// whose movables are proven critical, with turned boxes, discs and polygons; bad knobs refused.
#include "generator/clutter.hpp"
#include "generator/families.hpp"
#include "generator/suite.hpp"
#include "manipulation_plan/plan_json.hpp"
#include "manipulation_plan/validator.hpp"
#include "scene/scene_json.hpp"
#include "scene/scene_transform.hpp"
#include "scene/task_index.hpp"
#include "world/scene_check.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <set>

#include <unistd.h>

using namespace segman;
using namespace segman::generator;

namespace {

GenerationParameters clutter(int count, std::uint64_t seed = 3) {
  GenerationParameters p = default_parameters(Family::Clutter);
  p.count = count;
  p.seed = seed;
  return p;
}

bool turned(double angle) {
  const double quarter = std::acos(-1.0) / 2;
  return std::abs(std::remainder(angle, quarter)) > 1e-6;
}

/// A 2 m arena split by a wall along y = 0 with a gap of `gap` metres at x = 0, and a 0.2 m square
/// object below it, its goal above.
Scene gap_scene(double gap) {
  Scene s;
  s.task = "gap";
  s.arena_min = Vec2(-1.0, -1.0);
  s.arena_max = Vec2(1.0, 1.0);
  const double half = 0.5 * (2.0 - gap) * 0.5;  // half-length of each wall piece
  s.walls.push_back({"left", {Vec2(-1.0 + half, 0.0), Vec2(2.0 * half, 0.1), 0.0}});
  s.walls.push_back({"right", {Vec2(1.0 - half, 0.0), Vec2(2.0 * half, 0.1), 0.0}});
  s.agent = Agent{"ego", Vec2(0.6, -0.6), 0.1};
  s.bodies.push_back(Body{"obj", Vec2(0.0, -0.5), {NamedBox{"obj", RoundedBox{Vec2::Zero(), Vec2(0.2, 0.2), 0.0}}}});
  s.goal = Goal{"goal", Vec2(0.0, 0.5), Vec2(0.2, 0.2)};
  return s;
}

}  // namespace

TEST_CASE("clutter: the proof grid closes a gap narrower than the object, not a wider one", "[generator][clutter]") {
  // The 0.2 m object passes a 0.25 m gap; a 0.15 m gap is 5 cm too narrow, far beyond the grid's
  // 2 cm / sqrt 2 and the validator's 1 mm.
  CHECK_FALSE(translation_blocked(gap_scene(0.25), 0, Vec2(0.0, -0.5), Vec2(0.0, 0.5), 0.02, 1e-3));
  CHECK(translation_blocked(gap_scene(0.15), 0, Vec2(0.0, -0.5), Vec2(0.0, 0.5), 0.02, 1e-3));
  // 0.19 m is 1 cm too narrow: within the grid's slack, so not proven (the proof is conservative).
  CHECK_FALSE(translation_blocked(gap_scene(0.19), 0, Vec2(0.0, -0.5), Vec2(0.0, 0.5), 0.02, 1e-3));
}

TEST_CASE("clutter: a scene and its witness are a function of the suite's parameters and its index",
          "[generator][clutter]") {
  const GenerationParameters p = clutter(2);
  for (int i = 0; i < 2; ++i) {
    const auto a = generate_scene(p, i), b = generate_scene(p, i);
    REQUIRE(a);
    REQUIRE(b);
    CHECK(scene_to_text(a->scene) == scene_to_text(b->scene));
    REQUIRE(a->witness);
    CHECK(plan_to_json(*a->witness) == plan_to_json(*b->witness));
    CHECK(parse_scene(scene_to_json(a->scene), "generated").generator == a->scene.generator);
  }
  GenerationParameters other = p;
  other.seed = 4;
  CHECK(scene_to_text(generate_scene(other, 0)->scene) != scene_to_text(generate_scene(p, 0)->scene));
}

TEST_CASE("clutter: every witness validates, every movable is critical, the scene loads as a task",
          "[generator][clutter]") {
  for (const std::uint64_t seed : {1u, 2u}) {
    const GenerationParameters p = clutter(7, seed);
    for (int i = 0; i < p.count; ++i) {
      INFO("seed " << seed << " scene " << i);
      const auto made = generate_scene(p, i);
      REQUIRE(made);
      const Scene& scene = made->scene;
      const int k = movables_for(p, i);
      CHECK(static_cast<int>(scene.movable_obstacles.size()) == k);
      CHECK(scene.category == (k > 0 ? "with-obstacle" : "no-obstacle"));
      CHECK_NOTHROW(check_initial_state(scene, "generated"));
      // Through the file, as `segman_bench validate` reads them.
      const Scene loaded = parse_scene(scene_to_json(scene), "generated");
      const Plan witness = parse_plan(plan_to_json(*made->witness), "witness");
      const ValidationResult verdict = validate_plan(loaded, witness);
      INFO(verdict.summary);
      CHECK(verdict.valid);
      CHECK(verdict.pnp_count == k + 1);
      CHECK(witness.task == scene.task);
      // Each movable alone blocks the goal object; with none of them the grid finds the way.
      std::uint64_t movables = 0;
      for (const int j : scene.movable_obstacle_indices()) movables |= std::uint64_t{1} << j;
      for (const int j : scene.movable_obstacle_indices())
        CHECK(translation_blocked(scene, 0, scene.bodies[0].position, scene.goal.center, 0.02, 1e-3,
                                  movables & ~(std::uint64_t{1} << j)));
      CHECK_FALSE(translation_blocked(scene, 0, scene.bodies[0].position, scene.goal.center, 0.02, 1e-3, movables));
    }
  }
}

TEST_CASE("clutter: turned shapes of all three forms, walls and bodies", "[generator][clutter]") {
  const GenerationParameters p = clutter(6);
  std::set<ShapeKind> wall_kinds, part_kinds;
  int turned_walls = 0, turned_parts = 0;
  for (int i = 0; i < p.count; ++i) {
    const Scene scene = generate_scene(p, i)->scene;
    for (const NamedBox& w : scene.walls) {
      wall_kinds.insert(w.box.kind);
      turned_walls += w.box.kind != ShapeKind::Disc && turned(w.box.angle);
    }
    for (const Body& b : scene.bodies)
      for (const NamedBox& part : b.parts) {
        part_kinds.insert(part.box.kind);
        turned_parts += part.box.kind != ShapeKind::Disc && turned(part.box.angle);
      }
    CHECK(scene.generator->family == "clutter");
  }
  CHECK(wall_kinds.size() == 3);
  CHECK(part_kinds.size() == 3);
  CHECK(turned_walls >= 20);
  CHECK(turned_parts >= 5);
}

TEST_CASE("clutter: two goal objects, the second carried back through the gates", "[generator][clutter]") {
  GenerationParameters p = clutter(2);
  p.goals = {2, 2};
  p.movables = {1, 1};
  for (int i = 0; i < p.count; ++i) {
    const auto made = generate_scene(p, i);
    REQUIRE(made);
    CHECK(made->scene.more_goals.size() == 1);
    const ValidationResult verdict = validate_plan(made->scene, *made->witness);
    INFO(verdict.summary);
    CHECK(verdict.valid);
    CHECK(verdict.pnp_count == 3);
  }
}

TEST_CASE("clutter: generate with --rotate turns every family's scene, and a clutter witness with it", "[generator][clutter]") {
  GenerationParameters p = clutter(1);
  const auto plain = generate_scene(p, 0);
  p.rotate_degrees = 30.0;
  const auto rotated = generate_scene(p, 0);
  REQUIRE(plain);
  REQUIRE(rotated);
  CHECK(rotated->scene.task == plain->scene.task);
  CHECK(rotated->scene.generator->parameters.at("rotate_degrees") == 30.0);
  const PlaneTransform turn{30.0, false, Vec2::Zero()};
  CHECK((rotated->scene.agent.position - transform_point(plain->scene, turn, plain->scene.agent.position)).norm() < 1e-12);
  CHECK(validate_plan(rotated->scene, *rotated->witness).valid);
  // A lattice family turned by 90 degrees stays axis-aligned: the same walls, extents swapped.
  GenerationParameters grid = default_parameters(Family::Grid);
  grid.count = 1;
  const auto g0 = generate_scene(grid, 0);
  grid.rotate_degrees = 90.0;
  const auto g90 = generate_scene(grid, 0);
  REQUIRE(g0);
  REQUIRE(g90);
  CHECK(g90->scene.walls.size() == g0->scene.walls.size());
  CHECK(g90->scene.walls[0].box.size == Vec2(g0->scene.walls[0].box.size.y(), g0->scene.walls[0].box.size.x()));
  CHECK(g90->scene.walls[0].box.angle == 0.0);
}

TEST_CASE("clutter: a suite folder holds the scenes, the index and the witnesses", "[generator][clutter]") {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / ("segman-clutter-test-" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  const SuiteOutcome outcome = write_suite(dir, clutter(2));
  REQUIRE(outcome.complete());
  for (const std::string& task : outcome.written) {
    const Scene scene = load_task_scene(dir / (task + ".json"));
    CHECK(validate_plan(scene, load_plan(witness_file(dir, task))).valid);
  }
  CHECK(load_task_index(dir / "index.json").tasks == outcome.written);
  std::filesystem::remove_all(dir);
}

TEST_CASE("clutter: impossible knobs are refused naming the knob", "[generator][clutter]") {
  GenerationParameters p = clutter(1);
  p.clutter.density = {0.1, 0.6};
  CHECK_THROWS_WITH(check_parameters(p), Catch::Contains("--clutter"));
  p = clutter(1);
  p.clutter.density = {0.2, 0.1};
  CHECK_THROWS_WITH(check_parameters(p), Catch::Contains("--clutter"));
  p = clutter(1);
  p.movables = {0, 10};
  CHECK_THROWS_WITH(check_parameters(p), Catch::Contains("--movables"));
  p = clutter(1);
  p.goals = {1, 3};
  CHECK_THROWS_WITH(check_parameters(p), Catch::Contains("--goals"));
  p = clutter(1);
  p.rotate_degrees = std::nan("");
  CHECK_THROWS_WITH(check_parameters(p), Catch::Contains("--rotate"));
  p.rotate_degrees = 400.0;
  CHECK_THROWS_WITH(check_parameters(p), Catch::Contains("--rotate"));
}
