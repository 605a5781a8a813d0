// Bi-RRT (OMPL RRTConnect) in the agent and object-as-agent spaces: paths exist where they should,
// are collision-free between their waypoints, fail cleanly where no path exists, honour the
// passable mask and the blockers, and depend on the seed alone.
#include "motion/bi_rrt.hpp"
#include "motion/free_space.hpp"
#include "motion/lattice_path.hpp"
#include "manipulation_plan/clearance.hpp"
#include "manipulation_plan/polyline.hpp"
#include "motion_scenes.hpp"

#include <catch2/catch.hpp>

#include <cmath>

using namespace segman;

namespace {

/// Every point of the polyline at most `step` apart, both ends of each segment included.
std::vector<Vec2> points_along(const std::vector<Vec2>& path, double step) {
  return densify(path, step);
}

/// The agent disc at every millimetre of the path penetrates nothing (World::disc_collides at
/// zero tolerance). 1 mm is finer than the 5 mm the planner checks at: the planner's margin of
/// half its resolution must make the whole segment free, not just its checked states.
bool agent_path_collision_free(const World& world, const std::vector<Vec2>& path,
                               BodyMask ignore = 0) {
  for (const Vec2& p : points_along(path, 0.001))
    if (world.disc_collides(p, world.scene().agent.radius, ignore)) return false;
  return true;
}

/// The same for body `body` along its path: the body itself (World::body_collides) at every
/// millimetre, and its inflated object-as-agent footprint (World::box_collides) wherever it is
/// farther than one agent diameter from both ends (the own-footprint zones, RrtParameters).
bool object_path_collision_free(const World& world, int body, const std::vector<Vec2>& path,
                                BodyMask ignore = 0) {
  const RoundedBox inflated = object_as_agent_footprint(
      world.scene(), body, RrtParameters{}.object_min_side_in_agent_diameters);
  const double zone = 2.0 * world.scene().agent.radius;
  for (const Vec2& p : points_along(path, 0.001)) {
    if (world.body_collides(body, p, ignore)) return false;
    if ((p - path.front()).norm() < zone || (p - path.back()).norm() < zone) continue;
    RoundedBox placed = inflated;
    placed.center += p;
    if (world.box_collides(placed, ignore | body_bit(body))) return false;
  }
  return true;
}

bool segments_within(const std::vector<Vec2>& path, double range) {
  for (std::size_t i = 1; i < path.size(); ++i)
    if ((path[i] - path[i - 1]).norm() > range + 1e-9) return false;
  return true;
}

RrtParameters small_budget() {
  RrtParameters p;
  p.tries = 2;
  p.max_samples_per_try = 3000;
  p.time_budget_per_try = 30.0;  // far beyond 3000 samples: the cap decides, on any machine
  return p;
}

/// The agent query start -> goal fails with `without` (no contact exit), and with small_budget()
/// leaves its wedged start by one exit and ends at goal: the path found.
PathResult left_by_one_exit(const World& world, const Vec2& start, const Vec2& goal,
                            const RrtParameters& without) {
  const PathResult stuck = plan_agent_path(world, start, goal, 0, without);
  CHECK_FALSE(stuck.found);
  CHECK(stuck.contact_exits == 0);
  const PathResult left = plan_agent_path(world, start, goal, 0, small_budget());
  REQUIRE(left.found);
  CHECK(left.contact_exits == 1);
  CHECK(left.waypoints.front() == start);
  CHECK(left.waypoints.back() == goal);
  return left;
}

const Vec2 kMazeAgentStart(0.0, 0.0);
const Vec2 kMazeGoal(-1.5, 1.5);

/// The agent query across Maze Hard: from the agent's start to the goal centre in the maze room.
PathResult plan_across_maze(const World& world, const RrtParameters& parameters) {
  return plan_agent_path(world, kMazeAgentStart, kMazeGoal, 0, parameters);
}

}  // namespace

TEST_CASE("agent path across Maze Hard is found and collision-free between waypoints") {
  const Scene scene = test::maze_hard();
  const World world(scene);
  RrtParameters parameters = RrtParameters::pick_path();
  parameters.seed = 11;
  const PathResult result = plan_across_maze(world, parameters);
  REQUIRE(result.found);
  CHECK(result.status == PathResult::Status::Found);
  CHECK(result.failure.empty());
  REQUIRE(result.waypoints.size() >= 2);
  CHECK(result.waypoints.front() == kMazeAgentStart);
  CHECK(result.waypoints.back() == kMazeGoal);
  // Raw RRTConnect waypoints: no extension longer than the range. The straight line is blocked
  // (wall2_h/wall4_h), so the path is longer than the 2.12 m distance.
  CHECK(segments_within(result.waypoints, parameters.range));
  CHECK(path_length(result.waypoints) > (kMazeGoal - kMazeAgentStart).norm() + 0.1);
  CHECK(agent_path_collision_free(world, result.waypoints));
}

TEST_CASE("object-as-agent path from the goal object to the goal in Maze Hard") {
  const Scene scene = test::maze_hard();
  const World world(scene);
  const int obj = scene.goal_object_index();
  RrtParameters parameters = RrtParameters::object_path(0);
  parameters.seed = 5;
  const PathResult result = plan_object_path(world, obj, scene.goal.center, {}, parameters);
  REQUIRE(result.found);
  CHECK(result.waypoints.front() == scene.bodies[obj].position);
  CHECK(result.waypoints.back() == scene.goal.center);
  CHECK(segments_within(result.waypoints, RrtParameters::kObjectPathRangeCoarse));
  CHECK(object_path_collision_free(world, obj, result.waypoints));
  // The object enters the goal room through the 0.45 m gap between wall8_h (ends at x = -1.5)
  // and wall1_v (starts at x = -1.05) at y = 1.0: its centre crosses y = 1.0 within x in
  // [-1.5 + 0.2, -1.05 - 0.2] (0.4 m wide footprint).
  bool crossed = false;
  for (const Vec2& p : points_along(result.waypoints, 0.001))
    if (std::abs(p.y() - 1.0) < 0.0006) {
      crossed = true;
      CHECK(p.x() >= -1.3);
      CHECK(p.x() <= -1.25);
    }
  CHECK(crossed);
}

TEST_CASE("a walled-in start reports no path within the sample budget") {
  const Scene scene = test::walled_in_agent();
  const World world(scene);
  RrtParameters parameters = small_budget();
  parameters.disproof_first = false;
  const PathResult result = plan_agent_path(world, Vec2::Zero(), Vec2(1.5, 1.5), 0, parameters);
  CHECK_FALSE(result.found);
  CHECK(result.status == PathResult::Status::NoPathWithinBudget);
  CHECK(result.failure == "no path within budget");
  CHECK(result.waypoints.empty());
  // Every try ran to its sample cap: the budget, not the clock, ended the call.
  CHECK(result.tries == 2);
  CHECK(result.samples == 2L * parameters.max_samples_per_try);
  // With the lattice disproof no try runs at all: the room is closed.
  parameters.disproof_first = true;
  const PathResult disproved = plan_agent_path(world, Vec2::Zero(), Vec2(1.5, 1.5), 0, parameters);
  CHECK_FALSE(disproved.found);
  CHECK(disproved.status == PathResult::Status::NoPathWithinBudget);
  CHECK(disproved.disproved);
  CHECK(disproved.tries == 0);
  CHECK(disproved.samples == 0);
}

TEST_CASE("invalid start and goal are reported as such") {
  const Scene scene = test::empty_arena();
  const World world(scene);
  const RrtParameters parameters = small_budget();
  const Vec2 in_wall(1.98, 0.0);
  const PathResult start = plan_agent_path(world, in_wall, Vec2::Zero(), 0, parameters);
  CHECK(start.status == PathResult::Status::StartInvalid);
  CHECK(start.failure == "start invalid");
  const PathResult goal = plan_agent_path(world, Vec2::Zero(), in_wall, 0, parameters);
  CHECK(goal.status == PathResult::Status::GoalInvalid);
  CHECK(goal.failure == "goal invalid");
  CHECK(plan_agent_path(world, Vec2::Zero(), Vec2(5.0, 0.0), 0, parameters).failure ==
        "goal invalid");
  const PathResult same = plan_agent_path(world, Vec2::Zero(), Vec2::Zero(), 0, parameters);
  REQUIRE(same.found);
  CHECK(same.waypoints == std::vector<Vec2>{Vec2::Zero()});
}

TEST_CASE("nonsensical parameters are rejected") {
  const Scene scene = test::empty_arena();
  const World world(scene);
  RrtParameters parameters;
  parameters.range = 0.0;
  CHECK_THROWS_AS(plan_agent_path(world, Vec2::Zero(), Vec2(1, 1), 0, parameters),
                  std::invalid_argument);
  parameters = RrtParameters{};
  parameters.tries = 0;
  CHECK_THROWS_AS(plan_agent_path(world, Vec2::Zero(), Vec2(1, 1), 0, parameters),
                  std::invalid_argument);
  parameters = RrtParameters{};
  parameters.contact_exit_check_step = 0.0;
  CHECK_THROWS_AS(plan_agent_path(world, Vec2::Zero(), Vec2(1, 1), 0, parameters),
                  std::invalid_argument);
  parameters.contact_exit_length = 0.0;  // no straight exits, but the lattice exit needs it
  CHECK_THROWS_AS(plan_agent_path(world, Vec2::Zero(), Vec2(1, 1), 0, parameters),
                  std::invalid_argument);
  parameters.contact_exit_search_radius = 0.0;  // no exits at all: the step is not used
  CHECK(plan_agent_path(world, Vec2::Zero(), Vec2(1, 1), 0, parameters).found);
}

TEST_CASE("an endpoint may touch an obstacle within the endpoint tolerance") {
  const Scene scene = test::empty_arena();
  const World world(scene);
  RrtParameters parameters = small_budget();
  // The back wall's inner face is at x = 1.95: the disc (r = 0.2) touches it at x = 1.75, and
  // penetrates by 0.5 mm / 2 mm at x = 1.7505 / 1.752 (tolerance 1 mm).
  const PathResult touching = plan_agent_path(world, Vec2(1.75, 0.0), Vec2::Zero(), 0, parameters);
  REQUIRE(touching.found);
  // Every point but the touching start itself is collision-free.
  const std::vector<Vec2> after_start(touching.waypoints.begin() + 1, touching.waypoints.end());
  CHECK(agent_path_collision_free(world, after_start));
  CHECK(plan_agent_path(world, Vec2::Zero(), Vec2(1.7505, 0.0), 0, parameters).found);
  CHECK(plan_agent_path(world, Vec2(1.752, 0.0), Vec2::Zero(), 0, parameters).failure ==
        "start invalid");
}

TEST_CASE("the same seed gives the same path, another seed another path") {
  const Scene scene = test::maze_hard();
  const World world(scene);
  RrtParameters parameters;
  parameters.seed = 42;
  const PathResult first = plan_across_maze(world, parameters);
  // An unrelated query in between must not change the next result (no shared generator).
  RrtParameters other = parameters;
  other.seed = 3;
  REQUIRE(plan_object_path(world, scene.goal_object_index(), scene.goal.center, {}, other).found);
  const PathResult second = plan_across_maze(world, parameters);
  REQUIRE(first.found);
  REQUIRE(second.found);
  CHECK(first.waypoints == second.waypoints);
  CHECK(first.samples == second.samples);

  parameters.seed = 43;
  const PathResult third = plan_across_maze(world, parameters);
  REQUIRE(third.found);
  CHECK(third.waypoints != first.waypoints);
}

TEST_CASE("the passable mask lets the agent through an obstacle that closes the corridor") {
  const Scene scene = test::blocked_corridor();
  const World world(scene);
  const int obj1 = scene.body_index("obj1");
  const Vec2 start(-1.0, 0.0), goal(1.0, 0.0);
  RrtParameters parameters = small_budget();
  parameters.tries = 1;
  // The two halves are connected only through the corridor obj1 fills: no path exists.
  const PathResult blocked = plan_agent_path(world, start, goal, 0, parameters);
  CHECK(blocked.failure == "no path within budget");

  parameters.max_samples_per_try = 20000;
  const PathResult through = plan_agent_path(world, start, goal, body_bit(obj1), parameters);
  REQUIRE(through.found);
  CHECK(agent_path_collision_free(world, through.waypoints, body_bit(obj1)));
  // ... and it does go through obj1: with obj1 an obstacle again, some point of it collides.
  CHECK_FALSE(agent_path_collision_free(world, through.waypoints));
}

TEST_CASE("object-as-agent space honours passable bodies and extra blockers") {
  Scene scene = test::blocked_corridor();
  scene.bodies[0].position = Vec2(-1.5, -1.5);  // the goal object, left of the divider
  const World world(scene);
  const int obj = 0, obj1 = 1;
  const Vec2 goal(1.5, -1.5);
  RrtParameters parameters = RrtParameters::object_path(0);
  parameters.max_samples_per_try = 20000;
  parameters.tries = 1;

  CHECK(plan_object_path(world, obj, goal, {}, parameters).failure == "no path within budget");
  const ObjectSpaceOptions obj1_removed{body_bit(obj1), {}};
  const PathResult through = plan_object_path(world, obj, goal, obj1_removed, parameters);
  REQUIRE(through.found);
  CHECK(object_path_collision_free(world, obj, through.waypoints, body_bit(obj1)));
  // A blocker where obj1 was closes the corridor again, though obj1 itself is removed.
  const RoundedBox where_obj1_was{Vec2(0.0, 1.6), Vec2(0.3, 0.6), 0.02};
  const ObjectSpaceOptions blocked{body_bit(obj1), {where_obj1_was}};
  CHECK(plan_object_path(world, obj, goal, blocked, parameters).failure ==
        "no path within budget");
}

TEST_CASE("optional shortcutting and interpolation keep the path valid") {
  const Scene scene = test::maze_hard();
  const World world(scene);
  RrtParameters parameters;
  parameters.seed = 9;
  const PathResult raw = plan_across_maze(world, parameters);
  REQUIRE(raw.found);

  parameters.simplify = true;
  const PathResult shortcut = plan_across_maze(world, parameters);
  REQUIRE(shortcut.found);
  CHECK(shortcut.waypoints.front() == kMazeAgentStart);
  CHECK(shortcut.waypoints.back() == kMazeGoal);
  CHECK(path_length(shortcut.waypoints) < path_length(raw.waypoints));
  CHECK(agent_path_collision_free(world, shortcut.waypoints));

  parameters.simplify = false;
  parameters.interpolate_max_step = 0.01;
  const PathResult dense = plan_across_maze(world, parameters);
  REQUIRE(dense.found);
  CHECK(segments_within(dense.waypoints, 0.01));
  CHECK(dense.waypoints.size() > raw.waypoints.size());
  CHECK(path_length(dense.waypoints) == Approx(path_length(raw.waypoints)));
}

TEST_CASE("a start wedged against a contact is left by a checked exit segment") {
  // A corridor one agent diameter and 3 mm wide between a wall (left face x = 0.203) and a box
  // body (right face x = -0.1975), the agent (r = 0.2) at the origin just above the box, 0.5 mm
  // into its rounded top corner (centre (-0.2175, -0.0295), r 0.02): the start is valid at the
  // endpoint tolerance, but every state 5 mm away fails the interior check of the disc grown by
  // 2.5 mm (straight up keeps 0.2 mm, towards the wall 1.1 mm). 2 cm up the grown disc is free.
  Scene scene = test::empty_arena();
  scene.walls.push_back(test::wall_box("block", 0.453, -0.5, 0.5, 1.1, 0.0));
  const double corner_y = -std::sqrt(0.2195 * 0.2195 - 0.2175 * 0.2175);
  scene.bodies.push_back(test::box_body("wedge", -0.2975, corner_y + 0.02 - 0.1, 0.2, 0.2));
  const World world(scene);
  const Vec2 start = Vec2::Zero();
  const Vec2 goal(0.0, 1.0);
  REQUIRE(world.disc_body_distance(start, 0.2, 1).distance == Approx(-0.0005).margin(1e-5));

  RrtParameters without = small_budget();
  without.contact_exit_length = 0.0;  // no exit: the query fails as before the exits existed
  without.contact_exit_search_radius = 0.0;
  const RrtParameters parameters = small_budget();
  const PathResult left = left_by_one_exit(world, start, goal, without);
  REQUIRE(left.waypoints.size() >= 3);
  // The exit segment: the nearest direction to the goal (straight up) at 2 cm, no deeper into the
  // box than the endpoint tolerance anywhere; the rest of the path collision-free.
  CHECK(left.waypoints[1].x() == Approx(0.0).margin(1e-12));
  CHECK(left.waypoints[1].y() == Approx(0.02));
  for (const Vec2& p : points_along({start, left.waypoints[1]}, 1e-4))
    CHECK_FALSE(world.disc_collides(p, 0.2, 0, parameters.endpoint_tolerance));
  const std::vector<Vec2> after_exit(left.waypoints.begin() + 1, left.waypoints.end());
  CHECK(agent_path_collision_free(world, after_exit));

  // The same at the goal end: the query reversed leaves its wedged goal the same way.
  const PathResult back = plan_agent_path(world, goal, start, 0, small_budget());
  REQUIRE(back.found);
  CHECK(back.contact_exits == 1);
  CHECK(back.waypoints.back() == start);
  CHECK(back.waypoints[back.waypoints.size() - 2].y() == Approx(0.02));
}

TEST_CASE("a wedged start's exit slides along the body it touches, not into a wall") {
  // grid-080 of the generated suite as H-MaP left it at seed 1: the agent (r = 0.135) against the
  // west face of the box it released (0.18 m, origin (0.2121, 1.4121)), 2.1 mm from the end of a
  // wall (x <= -0.15, y 1.35..1.65). No straight exit; the lattice exit slides down the box's
  // face. Within the endpoint tolerance alone it cut the wall's corner 0.72 mm deep; held to
  // enter no wall beyond a motion resolution of the start, it passes the corner outside.
  Scene scene = test::empty_arena();
  scene.agent.radius = 0.135;
  scene.walls.push_back(test::wall_box("wall_5_11", -0.3, 1.5, 0.3, 0.3, 0.0));
  scene.bodies.push_back(test::box_body("released", 0.212122, 1.412131, 0.18, 0.18));
  const World world(scene);
  const Vec2 start(-0.01286793676192063, 1.4060794812640394);
  const Vec2 goal(-0.5, 0.9);
  REQUIRE(world.disc_body_distance(start, 0.135, 1).distance == Approx(0.0).margin(1e-4));
  const PathResult path = plan_agent_path(world, start, goal, 0, small_budget());
  REQUIRE(path.found);
  CHECK(path.contact_exits == 1);
  const RoundedBox disc{Vec2::Zero(), Vec2::Constant(2 * scene.agent.radius), scene.agent.radius};
  for (const NamedBox& wall : scene.walls) {
    INFO("wall " << wall.name);
    CHECK(path_clearance(path.waypoints, configuration_obstacle(wall.box, disc)) >= 0.0);
  }
  // The segment check with the endpoint tolerance alone takes a step 0.72 mm into the corner,
  // the rule refuses it.
  const AgentFreeSpace space(world, 0);
  const Vec2 a(-0.01286793676192063, 1.3310794812640394), b(-0.01786793676192063, 1.3260794812640393);
  CHECK(path_is_free(space, {a, b}, 5e-4, 2.5e-4, 1e-3));
  CHECK_FALSE(leaves_without_entering_walls(space, start, a, b, 5e-4, 1e-3, 0.005));
}

TEST_CASE("a start wedged in a passage exactly its width is left along a lattice exit") {
  // Wall (scenes/wall.json) as SeGMan left it at seed 16: the agent (r = 0.2) in the 0.4 m
  // passage between the front wall (face x = -1.95) and the end of the lower wall (face x = -1.55,
  // y -1.25..-1.15), touching both, with the object (0.3 m) pushed up against its top. No
  // straight segment of 5 cm reaches a state that passes the grown check; 9 cm down the passage
  // and 5 mm to the side one does.
  Scene scene = load_scene(std::string(SEGMAN_SCENES_DIR) + "/wall.json");
  scene.bodies[scene.goal_object_index()].position = Vec2(-1.761, -0.845);
  const World world(scene);
  const Vec2 start(-1.75, -1.195);
  const Vec2 goal(0.0, -1.6);

  RrtParameters straight_only = small_budget();
  straight_only.contact_exit_search_radius = 0.0;
  const RrtParameters parameters = small_budget();
  const PathResult left = left_by_one_exit(world, start, goal, straight_only);
  // Nowhere deeper than the endpoint tolerance; past the passage's end, clear of everything.
  for (const Vec2& p : points_along(left.waypoints, 1e-4))
    CHECK_FALSE(world.disc_collides(p, 0.2, 0, parameters.endpoint_tolerance));
  std::vector<Vec2> below;
  std::copy_if(left.waypoints.begin(), left.waypoints.end(), std::back_inserter(below),
               [](const Vec2& p) { return p.y() < -1.3; });
  REQUIRE(below.size() >= 2);
  CHECK(agent_path_collision_free(world, below));
}

namespace {

/// The empty arena split at x = 0 by a 0.1 m wall with one gap at y = 0, `side` wider than the
/// agent's diameter on each side (the gap is 2 r + 2 side).
Scene gap_of(double side) {
  Scene scene = test::empty_arena();
  const double half = scene.agent.radius + side;
  const double low = (-1.95 + -half) / 2, high = (1.95 + half) / 2;
  scene.walls.push_back(test::wall_box("below_gap", 0.0, low, 0.1, -half + 1.95, 0.0));
  scene.walls.push_back(test::wall_box("above_gap", 0.0, high, 0.1, 1.95 - half, 0.0));
  return scene;
}

}  // namespace

TEST_CASE("a Bi-RRT path keeps its clearance from the walls, exactly along every edge") {
  RrtParameters parameters = small_budget();
  parameters.clearance = 1e-3;
  REQUIRE(parameters.check_step() == Approx(3e-3));
  const Vec2 start(-1.0, 0.3), goal(1.0, -0.3);
  // The clearance narrows no passage: a gap 2.2 mm wider than the agent on each side is closed
  // (interior states grown by half the motion resolution, 2.5 mm), as it is without a clearance.
  {
    const Scene scene = gap_of(2.2e-3);
    const World world(scene);
    CHECK_FALSE(plan_agent_path(world, start, goal, 0, parameters).found);
  }
  // Through a 3 cm one every point of the path keeps 1 mm from every wall (the exact clearance
  // of the disc's configuration obstacles along each edge, manipulation_plan/clearance.hpp).
  const Scene scene = gap_of(0.03);
  const World world(scene);
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    RrtParameters seeded = parameters;
    seeded.seed = seed;
    const PathResult path = plan_agent_path(world, start, goal, 0, seeded);
    REQUIRE(path.found);
    const RoundedBox disc{Vec2::Zero(), Vec2::Constant(2 * scene.agent.radius), scene.agent.radius};
    for (const NamedBox& wall : scene.walls) {
      INFO("seed " << seed << ", wall " << wall.name);
      CHECK(path_clearance(path.waypoints, configuration_obstacle(wall.box, disc)) >= 1e-3 - 1e-9);
    }
  }
}

TEST_CASE("the clearance narrows no passage: the lattice threads a gap 3 mm wider than the agent",
          "[motion][clearance]") {
  // The gap of gap_of(3 mm), moved so that a row of the lattice (cells of 2 cm, centres at
  // lower + (j + 1/2) cell) runs through its middle: the lattice's interior states there keep
  // 3 mm from both sides, more than the 2.5 mm growth, so the row is open. (Grown by the
  // clearance too, 3.5 mm, it was closed.) The states along each motion are checked 3 mm apart,
  // so the path keeps 1 mm from every wall, exactly, along every edge.
  Scene scene = test::empty_arena();
  RrtParameters parameters = small_budget();
  parameters.clearance = 1e-3;
  const double cell = parameters.lattice_cell;
  const double lower = scene.arena_min.y();
  const double row = lower + (std::floor(-lower / cell) + 0.5) * cell;
  const double half = scene.agent.radius + 3e-3;
  scene.walls.push_back(test::wall_box("below_gap", 0.0, (-1.95 + row - half) / 2, 0.1, row - half + 1.95, 0.0));
  scene.walls.push_back(test::wall_box("above_gap", 0.0, (1.95 + row + half) / 2, 0.1, 1.95 - row - half, 0.0));
  const World world(scene);
  const AgentFreeSpace space(world, 0);
  const Vec2 start(-0.5, row), goal(0.5, row);
  const LatticePath path = plan_lattice_path(space, start, goal, parameters);
  REQUIRE(path.found);
  const RoundedBox disc{Vec2::Zero(), Vec2::Constant(2 * scene.agent.radius), scene.agent.radius};
  for (const NamedBox& wall : scene.walls) {
    INFO("wall " << wall.name);
    CHECK(path_clearance(path.waypoints, configuration_obstacle(wall.box, disc)) >= 1e-3 - 1e-9);
  }
  // Through the gap itself: the straight row, 3 mm from both sides.
  const RoundedBox below = configuration_obstacle(scene.walls[4].box, disc);
  CHECK(path_clearance(path.waypoints, below) == Approx(3e-3).margin(1e-6));
}
