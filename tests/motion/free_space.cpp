// The configuration spaces of Bi-RRT, the object-as-agent footprint rule and the polyline helpers,
// against hand-worked numbers.
#include "motion/free_space.hpp"
#include "manipulation_plan/clearance.hpp"
#include "manipulation_plan/polyline.hpp"
#include "motion_scenes.hpp"

#include <catch2/catch.hpp>

using namespace segman;

namespace {
/// The hand-worked numbers below inflate to a full agent diameter (0.4 m for r = 0.2).
RrtParameters full_inflation() {
  RrtParameters p;
  p.object_min_side_in_agent_diameters = 1.0;
  return p;
}
}  // namespace

TEST_CASE("object-as-agent footprint raises each side to the agent diameter") {
  Scene scene = test::empty_arena();  // obj 0.3 x 0.3, agent r = 0.2
  const RoundedBox square = object_as_agent_footprint(scene, 0, 1.0);
  CHECK(square.size.x() == Approx(0.4));
  CHECK(square.size.y() == Approx(0.4));
  CHECK(square.center.norm() == Approx(0.0).margin(1e-12));
  CHECK(square.corner_radius == Approx(0.02));

  // Maze Hard's numbers: 0.4 x 0.3 object, agent r = 0.18 -> only the short side grows, to 0.36.
  scene.agent.radius = 0.18;
  scene.bodies[0].parts[0].box.size = Vec2(0.4, 0.3);
  const RoundedBox maze = object_as_agent_footprint(scene, 0, 1.0);
  CHECK(maze.size.x() == Approx(0.4));
  CHECK(maze.size.y() == Approx(0.36));
  // Factor 0 keeps the object's own footprint.
  CHECK(object_as_agent_footprint(scene, 0, 0.0).size.y() == Approx(0.3));
}

TEST_CASE("a turned or polygonal object's footprint keeps its width in every direction",
          "[free_space][planar]") {
  // A 0.18 m box (corner radius 0.02) and a 0.27 m agent, raised to 0.9 agent diameters (0.243 m):
  // turned by 30 degrees, the raised square's diagonal (0.344 m) across a gate at another angle
  // was wider than the object that fits through it. The object's core corners lie 0.099 m from its
  // centre, 0.119 m with the skin, inside a disc of radius 0.1215: the footprint is that disc.
  Scene scene = test::empty_arena();
  scene.agent.radius = 0.135;
  scene.bodies[0].parts[0].box = RoundedBox{Vec2::Zero(), Vec2(0.18, 0.18), 0.02, 0.5236};
  const RoundedBox turned = object_as_agent_footprint(scene, 0, 0.9);
  CHECK(turned.size.x() == Approx(0.243));
  CHECK(turned.corner_radius == Approx(0.1215));
  // A long bar (0.5 x 0.1, turned): only the short side is raised; the corners round no further
  // than its core corner (0.23, 0.03) and skin 0.02 allow: the corner arc's centre
  // (0.25 - r, 0.1215 - r) lies r - 0.02 from it, r = 0.0915 (both ends of the bar touch).
  scene.bodies[0].parts[0].box = RoundedBox{Vec2::Zero(), Vec2(0.5, 0.1), 0.02, 0.3};
  const RoundedBox bar = object_as_agent_footprint(scene, 0, 0.9);
  CHECK(bar.size.x() == Approx(0.5));
  CHECK(bar.size.y() == Approx(0.243));
  CHECK(bar.corner_radius == Approx(0.0915).margin(1e-6));
  // A triangle: every core vertex, grown by the skin, lies inside its footprint.
  scene.bodies[0].parts[0].box =
      RoundedBox{Vec2::Zero(), Vec2::Zero(), 0.01, 0.0, ShapeKind::Polygon,
                 {Vec2(-0.09, -0.06), Vec2(0.09, -0.06), Vec2(0.0, 0.1)}};
  const RoundedBox triangle = object_as_agent_footprint(scene, 0, 0.9);
  for (const Vec2& v : core_vertices(scene.bodies[0].parts[0].box))
    CHECK(signed_distance(v, triangle) <= -0.01 + 1e-9);
  CHECK(triangle.corner_radius > 0.01);
  // Axis-aligned boxes keep the footprint they always had.
  scene.bodies[0].parts[0].box = RoundedBox{Vec2::Zero(), Vec2(0.18, 0.18), 0.02};
  CHECK(object_as_agent_footprint(scene, 0, 0.9).corner_radius == Approx(0.02));
}

TEST_CASE("the footprint of a compound body bounds all its parts") {
  Scene scene = test::empty_arena();
  scene.bodies[0].parts = {NamedBox{"a", RoundedBox{Vec2(-0.2, 0.0), Vec2(0.2, 0.1), 0.03}},
                           NamedBox{"b", RoundedBox{Vec2(0.3, 0.1), Vec2(0.4, 0.3), 0.02}}};
  // x from -0.3 (part a) to 0.5 (part b), y from -0.05 (both) to 0.25 (part b).
  const RoundedBox box = object_as_agent_footprint(scene, 0, 0.0);
  CHECK(box.center.x() == Approx(0.1));
  CHECK(box.center.y() == Approx(0.1));
  CHECK(box.size.x() == Approx(0.8));
  CHECK(box.size.y() == Approx(0.3));
  CHECK(box.corner_radius == Approx(0.02));  // the smaller radius keeps every part inside
  CHECK_THROWS_AS(object_as_agent_footprint(scene, 5, 1.0), std::invalid_argument);
}

TEST_CASE("signed distance of axis-aligned rounded boxes") {
  const RoundedBox a{Vec2(0.0, 0.0), Vec2(0.4, 0.2), 0.02};
  // Side by side: a's right face at x = 0.2, b's left face at x = 0.9.
  CHECK(rounded_box_distance(a, RoundedBox{Vec2(1.0, 0.0), Vec2(0.2, 0.2), 0.05}) == Approx(0.7));
  // Diagonal: core corners (0.18, 0.08) and (0.95, 0.95), less both radii.
  CHECK(rounded_box_distance(a, RoundedBox{Vec2(1.0, 1.0), Vec2(0.2, 0.2), 0.05}) ==
        Approx(std::hypot(0.77, 0.87) - 0.07));
  // Overlapping by 0.05 in x and 0.15 in y: the depth is the smaller overlap.
  CHECK(rounded_box_distance(a, RoundedBox{Vec2(0.25, 0.05), Vec2(0.2, 0.2), 0.0}) ==
        Approx(-0.05));
  const RoundedBox g = grown(a, 0.01);
  CHECK(g.size.x() == Approx(0.42));
  CHECK(g.size.y() == Approx(0.22));
  CHECK(g.corner_radius == Approx(0.03));
}

TEST_CASE("agent space: the disc against walls, with margin and tolerance") {
  const Scene scene = test::empty_arena();
  const World world(scene);
  const AgentFreeSpace space(world, 0);
  // The back wall's inner face is at x = 1.95; the disc (r = 0.2) at x = 1.7 leaves 0.05 m.
  CHECK(space.is_free(Vec2(1.7, 0.0)));
  CHECK(space.is_free(Vec2(1.7, 0.0), 0.04));
  CHECK_FALSE(space.is_free(Vec2(1.7, 0.0), 0.06));
  // At x = 1.76 it penetrates by 0.01 m: free only with a larger tolerance.
  CHECK_FALSE(space.is_free(Vec2(1.76, 0.0)));
  CHECK(space.is_free(Vec2(1.76, 0.0), 0.0, 0.02));
  // The goal object (0.3 x 0.3 at (1.5, -1.5), top face y = -1.35) is an obstacle unless passable:
  // the disc at y = -1.2 overlaps it by 0.05 m.
  CHECK_FALSE(space.is_free(Vec2(1.5, -1.2)));
  CHECK(AgentFreeSpace(world, body_bit(0)).is_free(Vec2(1.5, -1.2)));
}

TEST_CASE("object-as-agent space: inflated footprint, passable bodies and blockers") {
  const Scene scene = test::blocked_corridor();
  const World world(scene);
  const int obj = 0, obj1 = 1;
  const RrtParameters parameters = full_inflation();
  // The object's own World shape never blocks it, and the agent is not in this space.
  const Vec2 goal = scene.goal.center;
  CHECK(ObjectFreeSpace(world, obj, goal, {}, parameters).is_free(scene.bodies[obj].position));
  // In the corridor at (-0.45, 1.6) the inflated 0.4 x 0.4 footprint spans x -0.65..-0.25:
  // 0.1 m clear of obj1 (left face at x = -0.15); at (-0.3, 1.6) it overlaps obj1 by 0.05 m.
  const ObjectFreeSpace with_obj1(world, obj, goal, {}, parameters);
  CHECK(with_obj1.is_free(Vec2(-0.45, 1.6)));
  CHECK_FALSE(with_obj1.is_free(Vec2(-0.3, 1.6)));
  const ObjectFreeSpace obj1_removed(world, obj, goal, {body_bit(obj1), {}}, parameters);
  CHECK(obj1_removed.is_free(Vec2(-0.3, 1.6)));
  // A blocker 0.2 x 0.2 at (-0.9, 1.6): its right face (x = -0.8) is 0.15 m from the left face of
  // the footprint at (-0.45, 1.6) (x = -0.65).
  ObjectSpaceOptions blocked{body_bit(obj1), {RoundedBox{Vec2(-0.9, 1.6), Vec2(0.2, 0.2), 0.0}}};
  const ObjectFreeSpace with_blocker(world, obj, goal, blocked, parameters);
  CHECK(with_blocker.is_free(Vec2(-0.45, 1.6)));
  CHECK(with_blocker.is_free(Vec2(-0.45, 1.6), 0.14));
  CHECK_FALSE(with_blocker.is_free(Vec2(-0.45, 1.6), 0.16));
  CHECK_FALSE(with_blocker.is_free(Vec2(-0.65, 1.6)));
  const RoundedBox placed = with_blocker.footprint_at(Vec2(-0.45, 1.6), 0.01);
  CHECK(placed.center.x() == Approx(-0.45));
  CHECK(placed.size.x() == Approx(0.42));
}

TEST_CASE("object-as-agent space uses the own footprint near the start and the goal") {
  const Scene scene = test::empty_arena();  // obj 0.3 x 0.3 at (1.5, -1.5), agent r = 0.2
  const World world(scene);
  // A goal 0.16 m below the top wall's inner face (y = 1.95): the object itself fits there
  // (0.01 m gap), its inflated 0.4 x 0.4 footprint would penetrate the wall by 0.04 m.
  const Vec2 goal(1.0, 1.79);
  const ObjectFreeSpace space(world, 0, goal, {}, full_inflation());
  CHECK(space.is_free(goal));
  CHECK(space.footprint_at(goal).size.x() == Approx(0.3));
  // Within one agent diameter (0.4 m) of the goal the own footprint applies, beyond it the
  // inflated one.
  CHECK(space.is_free(Vec2(0.65, 1.79)));
  CHECK_FALSE(space.is_free(Vec2(0.55, 1.79)));
  CHECK(space.footprint_at(Vec2(0.55, 1.79)).size.x() == Approx(0.4));
  // The inflated footprint fits at the start (1.5, -1.5): no zone there.
  CHECK(space.footprint_at(Vec2(1.5, -1.4)).size.x() == Approx(0.4));
}

TEST_CASE("the start zone applies only where the inflated footprint does not fit") {
  Scene scene = test::empty_arena();
  scene.bodies[0].position = Vec2(1.5, -1.79);  // 0.01 m above the bottom wall's face (-1.95)
  const World world(scene);
  const ObjectFreeSpace space(world, 0, Vec2(-1.0, 0.0), {}, full_inflation());
  CHECK(space.is_free(Vec2(1.5, -1.79)));
  CHECK(space.footprint_at(Vec2(1.5, -1.6)).size.x() == Approx(0.3));
  CHECK(space.footprint_at(Vec2(1.5, -1.3)).size.x() == Approx(0.4));
}

TEST_CASE("densify bounds the spacing and keeps the original points") {
  const std::vector<Vec2> path{Vec2(0, 0), Vec2(0.1, 0), Vec2(0.1, 0.05)};
  const std::vector<Vec2> dense = densify(path, 0.03);
  // 0.1 m -> 4 pieces of 0.025 m, 0.05 m -> 2 pieces of 0.025 m: 1 + 4 + 2 points.
  REQUIRE(dense.size() == 7);
  CHECK(dense[4] == path[1]);
  CHECK(dense.back() == path.back());
  for (std::size_t i = 1; i < dense.size(); ++i)
    CHECK((dense[i] - dense[i - 1]).norm() == Approx(0.025));
  CHECK(path_length(dense) == Approx(0.15));
  CHECK(densify(path, 0.0) == path);
}

TEST_CASE("path_is_free checks between waypoints at the given step") {
  Scene scene = test::empty_arena();
  scene.walls.push_back(test::wall_box("thin", 0.0, 0.0, 0.02, 1.0, 0.005));
  const World world(scene);
  const AgentFreeSpace space(world, 0);
  const std::vector<Vec2> crossing{Vec2(-1.0, 0.0), Vec2(1.0, 0.0)};
  CHECK_FALSE(path_is_free(space, crossing, 0.01));
  // Checking only the ends misses the wall: the step is what makes the check continuous.
  CHECK(path_is_free(space, crossing, 3.0));
  CHECK(path_is_free(space, {Vec2(-1.0, 1.0), Vec2(1.0, 1.0)}, 0.01));
  CHECK_THROWS_AS(path_is_free(space, crossing, 0.0), std::invalid_argument);
}

TEST_CASE("a body of several parts moves as its parts, not as their bound") {
  // A hook like Lock's lock: a bar 0.1 x 0.8 (x -0.05..0.05) and an arm 0.6 x 0.1 on its top
  // (x 0..0.6, y 0.35..0.45), origin at (0, 0); a 0.2 x 0.2 box `inside` sits under the arm at
  // (0.35, 0.0). The bound (x -0.05..0.6, y -0.4..0.45) covers the box wherever the hook is near.
  Scene scene = test::empty_arena();
  scene.bodies.push_back(Body{"hook",
                              Vec2::Zero(),
                              {NamedBox{"bar", RoundedBox{Vec2(0.0, 0.0), Vec2(0.1, 0.8), 0.0}},
                               NamedBox{"arm", RoundedBox{Vec2(0.3, 0.4), Vec2(0.6, 0.1), 0.0}}}});
  scene.bodies.push_back(test::box_body("inside", 0.35, 0.0, 0.2, 0.2));
  scene.agent.position = Vec2(-1.0, -1.0);
  const World world(scene);
  const ObjectFreeSpace space(world, 1, Vec2(-1.0, 1.0), {}, full_inflation());
  // Where it stands: the bar's right face (x 0.05) is 0.2 m left of the box (x 0.25..0.45), the
  // arm's lower face (y 0.35) 0.25 m above it.
  CHECK(space.is_free(Vec2::Zero()));
  CHECK(space.is_free(Vec2::Zero(), 0.19));
  CHECK_FALSE(space.is_free(Vec2::Zero(), 0.21));
  // 0.15 m to the right the bar is 0.05 m from the box; 0.25 m to the right it overlaps it.
  CHECK(space.is_free(Vec2(0.15, 0.0)));
  CHECK_FALSE(space.is_free(Vec2(0.25, 0.0)));
  // Up by 0.2 m: the arm is 0.45 m above the box, the bar still 0.2 m left of it.
  CHECK(space.is_free(Vec2(0.0, 0.2)));
}
