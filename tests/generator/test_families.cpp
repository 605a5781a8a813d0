// The procedural families: deterministic scenes whose certificate holds, whose geometry is the
// lattice's, and whose bad knobs are refused.
#include "generator/families.hpp"
#include "generator/suite.hpp"
#include "scene/input_error.hpp"
#include "scene/scene_json.hpp"
#include "scene/task_index.hpp"
#include "world/scene_check.hpp"
#include "world/world.hpp"

#include <catch2/catch.hpp>

#include <fstream>
#include <iterator>

#include <unistd.h>

using namespace segman;
using namespace segman::generator;

namespace {

GenerationParameters small(Family family, int count) {
  GenerationParameters p = default_parameters(family);
  p.count = count;
  p.seed = 7;
  return p;
}

struct Scratch {
  std::filesystem::path path = std::filesystem::temp_directory_path() /
                               ("segman-generator-test-" + std::to_string(::getpid()));
  Scratch() { std::filesystem::remove_all(path); }
  ~Scratch() { std::filesystem::remove_all(path); }
};

}  // namespace

TEST_CASE("a scene is a function of the suite's parameters and its index", "[generator]") {
  for (const Family family : {Family::Grid, Family::Rooms, Family::Large}) {
    const GenerationParameters p = small(family, 3);
    for (int i = 0; i < 3; ++i) {
      const auto a = generate_scene(p, i), b = generate_scene(p, i);
      REQUIRE(a);
      REQUIRE(b);
      CHECK(scene_to_text(a->scene) == scene_to_text(b->scene));
      // The scene file holds the record and loads back to the same scene.
      CHECK(parse_scene(scene_to_json(a->scene), "generated").generator == a->scene.generator);
    }
    GenerationParameters other = p;
    other.seed = 8;
    CHECK(scene_to_text(generate_scene(other, 0)->scene) != scene_to_text(generate_scene(p, 0)->scene));
  }
}

TEST_CASE("every generated scene passes its certificate again and loads as a task", "[generator]") {
  for (const Family family : {Family::Grid, Family::Rooms}) {
    const GenerationParameters p = small(family, 7);
    for (int i = 0; i < p.count; ++i) {
      INFO(family_name(family) << " scene " << i);
      const auto made = generate_scene(p, i);
      REQUIRE(made);
      const int k = movables_for(p, i);
      CHECK(static_cast<int>(made->puzzle.boxes.size()) == k);
      CHECK(solve_cell_puzzle(made->puzzle, BoxRule::Removed, p.solver_budget).solved());
      if (k > 0)
        CHECK(solve_cell_puzzle(made->puzzle, BoxRule::AsWalls, p.solver_budget).status ==
              CellSolution::Status::Unsolvable);
      CHECK(solve_cell_puzzle(made->puzzle, BoxRule::Movable, p.solver_budget).solved());
      const Scene& scene = made->scene;
      CHECK(scene.movable_obstacles.size() == static_cast<std::size_t>(k));
      CHECK(scene.category == (k > 0 ? "with-obstacle" : "no-obstacle"));
      CHECK(scene.generator->parameters.at("movables") == k);
      CHECK_NOTHROW(check_initial_state(scene, "generated"));
      const World world(scene);
      CHECK_FALSE(world.body_collides(scene.goal_object_index(), scene.goal.center));
    }
  }
}

TEST_CASE("multi-object scenes (--goals): further goal objects, each solvable alone, on free cells",
          "[generator][multi]") {
  for (const Family family : {Family::Grid, Family::Rooms}) {
    GenerationParameters p = small(family, 6);
    p.goals = {2, 3};
    p.movables = {0, 1};
    int with_precedence = 0;
    for (int i = 0; i < p.count; ++i) {
      INFO(family_name(family) << " scene " << i);
      const auto made = generate_scene(p, i);
      REQUIRE(made);
      // Counts spread independently: movables 0, 1, 0, 1, ...; goals 2, 2, 3, 3, 2, 2.
      CHECK(movables_for(p, i) == i % 2);
      const int goals = goals_for(p, i);
      CHECK(goals == 2 + (i / 2) % 2);
      const CellPuzzle& puzzle = made->puzzle;
      REQUIRE(static_cast<int>(puzzle.more_goals.size()) == goals - 1);
      std::vector<Cell> taken{puzzle.agent, puzzle.object, puzzle.goal};
      taken.insert(taken.end(), puzzle.boxes.begin(), puzzle.boxes.end());
      for (const auto& g : puzzle.more_goals) {
        for (const Cell c : {g.object, g.goal}) {
          CHECK(std::find(taken.begin(), taken.end(), c) == taken.end());
          taken.push_back(c);
        }
        CHECK(puzzle.map.distances(g.object)[static_cast<std::size_t>(g.goal)] >= p.min_goal_distance);
        CHECK(solve_cell_puzzle(CellPuzzle{puzzle.map, puzzle.agent, g.object, g.goal, {}, {}},
                                BoxRule::Removed, p.solver_budget)
                  .solved());
      }
      // The primary puzzle's certificate is untouched by them.
      CHECK(solve_cell_puzzle(puzzle, BoxRule::Movable, p.solver_budget).solved());
      const Scene& scene = made->scene;
      REQUIRE(scene.object_goals().size() == static_cast<std::size_t>(goals));
      CHECK(scene.more_goals[0].object == "gobj2");
      CHECK(scene.more_goals[0].goal.name == "goal2");
      CHECK(scene.generator->parameters.at("goals") == goals);
      with_precedence += scene.generator->certificate.at("precedences") > 0 ? 1 : 0;
      // Written as format 3 and read back, and a task.
      CHECK(scene_to_json(scene)["format_version"] == 3);
      CHECK(scene_to_text(parse_scene(scene_to_json(scene), "generated")) == scene_to_text(scene));
      CHECK_NOTHROW(check_initial_state(scene, "generated"));
    }
    CHECK(with_precedence > 0);
  }
  // One goal object: no trace of the knob in the scene.
  const auto one = generate_scene(small(Family::Grid, 1), 0);
  REQUIRE(one);
  CHECK(one->scene.more_goals.empty());
  CHECK(one->scene.generator->parameters.count("goals") == 0);
}

TEST_CASE("the lattice becomes walls, bodies and a goal at cell centres", "[generator]") {
  // 3 x 3 cells of 0.3 m, one wall cell in the middle: a 0.9 m interior, the fence outside it.
  CellPuzzle puzzle{CellMap(3, 3), 0, 2, 8, {6}, {}};
  puzzle.map.set_wall(4, true);
  const Scene s = scene_from_puzzle(puzzle, LatticeParameters{});
  CHECK(s.arena_min.isApprox(Vec2(-0.55, -0.55)));
  CHECK(s.arena_max.isApprox(Vec2(0.55, 0.55)));
  REQUIRE(s.walls.size() == 5);  // four fence sides and the one wall cell
  CHECK(s.walls[4].box.center.isZero(1e-12));
  CHECK(s.walls[4].box.size.isApprox(Vec2(0.3, 0.3)));
  CHECK(s.agent.position.isApprox(Vec2(-0.3, -0.3)));
  CHECK(s.agent.radius == 0.135);
  CHECK(s.bodies[0].position.isApprox(Vec2(0.3, -0.3)));
  CHECK(s.bodies[1].position.isApprox(Vec2(-0.3, 0.3)));
  CHECK(s.bodies[1].parts[0].box.size.isApprox(Vec2(0.18, 0.18)));
  CHECK(s.goal.center.isApprox(Vec2(0.3, 0.3)));
  CHECK(s.movable_obstacles == std::vector<std::string>{"obj1"});
}

TEST_CASE("adjacent wall cells merge into one box", "[generator]") {
  CellPuzzle puzzle{CellMap(4, 3), 0, 1, 3, {}, {}};
  for (const Cell c : {4, 5, 8, 9}) puzzle.map.set_wall(c, true);  // a 2 x 2 block
  const Scene s = scene_from_puzzle(puzzle, LatticeParameters{});
  REQUIRE(s.walls.size() == 5);
  CHECK(s.walls[4].box.size.isApprox(Vec2(0.6, 0.6)));
}

TEST_CASE("impossible knobs are refused naming the knob", "[generator]") {
  GenerationParameters p = small(Family::Grid, 1);
  p.movables = {0, 200};
  CHECK_THROWS_WITH(check_parameters(p), Catch::Contains("--movables"));
  p = small(Family::Grid, 1);
  p.lattice.agent_radius = 0.2;
  CHECK_THROWS_WITH(check_parameters(p), Catch::Contains("--agent-radius"));
  p = small(Family::Rooms, 1);
  p.rooms.rooms_per_side = {4, 4};
  CHECK_THROWS_WITH(check_parameters(p), Catch::Contains("--rooms"));
  for (const Range<int> goals : {Range<int>{0, 2}, Range<int>{3, 2}, Range<int>{1, 13}}) {
    p = small(Family::Grid, 1);
    p.goals = goals;
    CHECK_THROWS_WITH(check_parameters(p), Catch::Contains("--goals"));
  }
  p = small(Family::Grid, 1);
  p.movables = {30, 30};  // 13 x 13 cells at up to 35 % walls cannot hold 30 boxes on one route
  p.attempts = 20;
  CHECK_NOTHROW(check_parameters(p));
  std::string why;
  CHECK_FALSE(generate_scene(p, 0, &why));
  CHECK_FALSE(why.empty());
}

TEST_CASE("a suite folder is scenes and an index; a second family is appended", "[generator]") {
  Scratch dir;
  const SuiteOutcome grid = write_suite(dir.path, small(Family::Grid, 2));
  REQUIRE(grid.complete());
  const SuiteOutcome rooms = write_suite(dir.path, small(Family::Rooms, 2));
  REQUIRE(rooms.complete());
  const TaskIndex index = load_task_index(dir.path / "index.json");
  CHECK(index.tasks == std::vector<std::string>{"grid-000", "grid-001", "rooms-000", "rooms-001"});
  CHECK(load_scene(dir.path / "rooms-001.json").generator->family == "rooms");
  // The same family again would overwrite: refused before anything is written.
  CHECK_THROWS_AS(write_suite(dir.path, small(Family::Grid, 1)), InputError);
  CHECK(load_task_index(dir.path / "index.json").tasks.size() == 4);
}

TEST_CASE("a suite made by several jobs is the suite made by one, file for file", "[generator]") {
  Scratch one, three;
  std::filesystem::path three_path = three.path.string() + "-jobs";
  std::filesystem::remove_all(three_path);
  const GenerationParameters p = small(Family::Grid, 5);
  REQUIRE(write_suite(one.path, p).complete());
  REQUIRE(write_suite(three_path, p, {}, 3).complete());
  const auto text = [](const std::filesystem::path& file) {
    std::ifstream in(file);
    return std::string(std::istreambuf_iterator<char>(in), {});
  };
  CHECK(load_task_index(three_path / "index.json").tasks.size() == 5);
  for (const std::string name : {"index.json", "grid-000.json", "grid-002.json", "grid-004.json"})
    CHECK(text(one.path / name) == text(three_path / name));
  std::filesystem::remove_all(three_path);
}
