// The regrasp-aware object route (planner/regrasp_route.hpp) on hand-drawn lattices of
// 0.3 m cells (a 0.27 m agent, 0.18 m boxes: a one-cell corridor leaves the agent 1.5 cm a side).
#include "optimization/clearance.hpp"
#include "planner/regrasp_placement.hpp"
#include "planner/regrasp_route.hpp"
#include "planner/segman_parameters.hpp"
#include "planner_test_support.hpp"
#include "world/world.hpp"

#include <catch2/catch.hpp>

using namespace segman;

namespace {

RegraspRoute route_of(const std::vector<std::string>& rows) {
  const Scene scene = test::lattice_scene("route", rows);
  World world(scene);
  return plan_regrasp_route(world, scene.goal_object_index(), scene.agent.position,
                            scene.goal.center, RegraspRouteParameters{}, {});
}

}  // namespace

TEST_CASE("regrasp-aware route: a straight corridor is one push", "[planner][regrasp_route]") {
  const RegraspRoute route = route_of({"A.O..G"});
  INFO(route.failure);
  REQUIRE(route.found);
  REQUIRE(route.legs.size() == 1);
  // The agent behind the object (west of it), the object carried 0.9 m east.
  CHECK(route.legs[0].grasp_offset.x() < 0.0);
  CHECK(route.legs[0].object_path.size() == 2);
  CHECK((route.legs[0].object_path.back() - route.legs[0].object_path.front()).norm() ==
        Approx(0.9).margin(1e-9));
}

TEST_CASE("regrasp-aware route: a corner of a one-cell corridor is turned from the other side",
          "[planner][regrasp_route]") {
  // Pushed east into the corner, the object can go north only if pulled from the north: the
  // agent goes round by the loop (west column, top row) to the arm above it.
  const RegraspRoute route = route_of({".......",
                                       ".####G#",
                                       ".####.#",
                                       "A.O...#"});
  INFO(route.failure);
  REQUIRE(route.found);
  REQUIRE(route.legs.size() == 2);
  const RouteLeg& east = route.legs[0];
  const RouteLeg& north = route.legs[1];
  CHECK(east.grasp_offset.x() < 0.0);     // pushed from the west
  CHECK(north.grasp_offset.y() > 0.0);    // pulled from the north
  CHECK((east.object_path.back() - east.object_path.front()).norm() == Approx(0.9).margin(1e-9));
  CHECK((north.object_path.back() - north.object_path.front()).norm() == Approx(0.6).margin(1e-9));
}

TEST_CASE("regrasp-aware route: no route when the agent cannot get round",
          "[planner][regrasp_route]") {
  // The same corner without the loop: in the corner the agent is west of the object, and no
  // side but the west one is reachable; pushing west only undoes the carry.
  const RegraspRoute route = route_of({"######G#",
                                       "######.#",
                                       "A.O....#"});
  CHECK_FALSE(route.found);
  // The agent reaches the west side: the object's way is what fails.
  CHECK_FALSE(route.no_side_reached);
}

TEST_CASE("regrasp-aware route: an agent walled off from the object is told apart",
          "[planner][regrasp_route]") {
  // The object's way east is open, but the agent is shut off from every side of it: that is the
  // agent's way to the object (Phase II's termination test then leaves it to the next round's
  // pick plan; a large generated scene spent its cutoff rejecting such nodes).
  const RegraspRoute route = route_of({"A#O..G"});
  CHECK_FALSE(route.found);
  CHECK(route.no_side_reached);
}

TEST_CASE("following a route: the leg's grasp is slid off a corridor wall",
          "[planner][regrasp_route]") {
  // The box (0.18 m) and its goal 15.3 mm off the corridor's middle, towards the north wall: the
  // west face's middle, the route's push grasp, is 0.3 mm into that wall (maze-021 seed 1: a
  // route's grasp 0.3 mm into a corridor wall, and the plan kept it). The transit ends at the
  // grasp slid down the face instead, and keeps the optimizer's wall clearance.
  Scene scene = test::lattice_scene("route-off-middle", {"A.O..G"});
  const int body = scene.goal_object_index();
  scene.bodies[body].position.y() += 0.0153;
  scene.goal.center.y() += 0.0153;  // a straight push still ends on it
  const MovingShape agent = MovingShape::agent(scene.agent.radius);
  World world(scene);
  // One leg: pushed from the west face's middle (offset: half the box and the agent radius)
  // straight to the goal, as the route search gives it (grasp_offsets, a face middle).
  RegraspRoute route;
  route.found = true;
  route.legs = {RouteLeg{Vec2(-(0.09 + scene.agent.radius), 0.0),
                         {scene.bodies[body].position, scene.goal.center}}};
  const Vec2 middle = route.legs[0].object_path.front() + route.legs[0].grasp_offset;
  REQUIRE_FALSE(keeps_wall_clearance(world, agent, middle, 0.0));
  const SegmanParameters params;
  std::mt19937_64 rng(1);
  ManipulationState state = ManipulationState::initial(scene);
  const RouteFollowing following = follow_regrasp_route(
      world, scene, state, body, route, params, rng, Deadline(test::kTestDeadlineS), {});
  REQUIRE(following.reached);
  // Every motion keeps the clearance, the transit to the grasp (and the reach the pick adds to
  // it) included; the route's own grasp was on it.
  for (const Segment& segment : state.plan.segments) {
    if (segment.kind != Segment::Kind::Transit) continue;
    CHECK(path_keeps_wall_clearance(world, agent, segment.agent_path,
                                    params.komo.wall_clearance - 1e-9));
  }
}
