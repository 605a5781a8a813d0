// Phase II's path questions (paper IV-B.1, IV-B.2): the grasp neighbourhood space, preliminary
// elimination on the committed scenes against the hand-worked geometry, the first batch of
// object sets and the carry-over of re-selection discounts.
#include "planner/phase2/blocked_path.hpp"
#include "planner/phase2/grasp_neighbourhood.hpp"
#include "planner/phase2/object_set_selection.hpp"
#include "planner_test_support.hpp"
#include "scene/scene_json.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <string>

using namespace segman;

namespace {

Scene task(const std::string& name) {
  return load_scene(std::string(SEGMAN_SCENES_DIR) + "/" + name + ".json");
}

ObjectSet bodies(const Scene& scene, std::initializer_list<const char*> names) {
  ObjectSet out;
  for (const char* name : names) out.push_back(scene.body_index(name));
  return out;
}

}  // namespace

TEST_CASE("the grasp neighbourhood of a body is free, other bodies and walls are not",
          "[phase2][search]") {
  // Two Blocks: obj1 is the 0.2 x 0.9 bar at (-0.75, -1.3), obj2 the 0.9 x 0.2 bar at
  // (-1.4, -0.75); the agent's radius is 0.2.
  const Scene scene = task("two-blocks");
  const World world(scene);
  const int obj1 = scene.body_index("obj1"), obj2 = scene.body_index("obj2");
  const GraspNeighbourhoodSpace space(world, obj1, 0);
  CHECK(space.is_free({-0.75, -1.3}));   // obj1's centre: inside the neighbourhood
  CHECK(space.is_free({-0.5, -1.3}));    // disc overlaps obj1 by 0.05 only
  CHECK(space.is_free({0.0, 0.0}));      // open floor
  CHECK_FALSE(space.is_free({-1.4, -0.75}));  // obj2's centre
  CHECK_FALSE(space.is_free({-1.9, 0.0}));    // in the outer wall
  // Where the disc overlaps obj2 and not obj1: obj2 is an obstacle (x -1.4, 0.3 above its top
  // face: 0.1 of overlap; 0.65 left of obj1's left face).
  CHECK_FALSE(space.is_free({-1.4, -0.55}));
  // obj2 passable: the same point is free.
  CHECK(GraspNeighbourhoodSpace(world, obj1, body_bit(obj2)).is_free({-1.4, -0.55}));

  RrtParameters rrt;
  rrt.seed = 3;
  const PathResult path =
      plan_path_to_grasp_neighbourhood(world, scene.agent.position, obj1, 0, rrt);
  REQUIRE(path.found);
  CHECK((path.waypoints.back() - Vec2(-0.75, -1.3)).norm() < 1e-9);  // ends at the centre
}

TEST_CASE("preliminary elimination on Two Blocks: the goal pocket opens with either bar removed",
          "[phase2][search]") {
  // The goal (-1.3, -1.3) sits in the corner pocket closed by obj1 (right) and obj2 (top): the
  // gaps at their ends (obj1 to the bottom wall 0.2 m, obj2 to the left wall 0.05 m) are
  // narrower than the goal object's object-as-agent footprint (0.4 m).
  const Scene scene = task("two-blocks");
  World world(scene);
  const SegmanParameters params;
  const BlockedPathQuery query(world, BlockedPath::GoalObjectToGoal, params);
  std::mt19937_64 rng(5);
  const Vec2 agent = scene.agent.position;
  const Deadline none(0.0);
  CHECK_FALSE(query.path_with_removed(agent, {}, rng, none).found);
  CHECK(query.path_with_removed(agent, bodies(scene, {"obj1"}), rng, none).found);
  CHECK(query.path_with_removed(agent, bodies(scene, {"obj2"}), rng, none).found);
  CHECK_FALSE(query.is_clear(agent, rng, none));
  // With obj1 moved out of the way (to the open floor), the path exists: termination holds.
  world.set_body_position(scene.body_index("obj1"), Vec2(0.5, 1.0));
  CHECK(query.is_clear(agent, rng, none));
}

TEST_CASE("the first batch of Four Blocks keeps the two pairs that open the agent's pocket",
          "[phase2][search]") {
  // The agent (-1.3, -1.3) is boxed in by obj4 (1.0 x 0.2 at (-1.4, -0.75), above it) and obj2
  // (0.2 x 1.0 at (-0.75, -1.2), right of it); obj1 (above obj4) and obj3 (right of obj2) close
  // the next ring. Type 0, smallest subsets first, y = 2 survivors:
  //   {obj1} {obj2} {obj3} {obj4}: one bar removed leaves the other ring closed;
  //   {obj1, obj2}: a 0.3 m slot between obj4's end (x = -0.9) and obj3 (x = -0.6) remains;
  //   {obj1, obj3}: obj2 and obj4 still close the pocket;
  //   {obj1, obj4}: the way up is open  -> survives;
  //   {obj2, obj3}: the way right is open -> survives; the batch stops.
  const Scene scene = task("four-blocks");
  World world(scene);
  const SegmanParameters params;
  const BlockedPathQuery query(world, BlockedPath::AgentToGoalObject, params);
  ObjectSetSelection selection(query, scene.movable_obstacle_indices(),
                               scene.initial_configuration(), params.phase2);
  std::mt19937_64 rng(11);
  const EliminationBatch batch = selection.next_batch(rng, Deadline(0.0));
  REQUIRE(batch.tried.size() == 8);
  CHECK(batch.survived == std::vector<bool>{false, false, false, false, false, false, true, true});
  REQUIRE(selection.survivors().size() == 2);
  CHECK(selection.survivors()[0].subset == bodies(scene, {"obj1", "obj4"}));
  CHECK(selection.survivors()[1].subset == bodies(scene, {"obj2", "obj3"}));
  // Each removal path runs from the agent into the goal object's grasp neighbourhood.
  for (const SurvivingSubset& s : selection.survivors()) {
    CHECK((s.removal_path.front() - scene.agent.position).norm() < 1e-9);
    CHECK((s.removal_path.back() - Vec2(-1.5, 1.5)).norm() < 1e-9);
  }
  CHECK_FALSE(selection.exhausted());

  // Re-selection discounts survive the re-clustering of the next batch: w_o = (1/|o_set|)^2
  // sqrt(|C_i| / max |C_k|) 0.8^selections.
  selection.discount(0);
  selection.discount(0);
  const EliminationBatch second = selection.next_batch(rng, Deadline(0.0));
  CHECK(second.survivors >= 1);
  const SubsetScores& scores = selection.scores();
  CHECK(scores.selections(0) == 2);
  CHECK(scores.weight(0) ==
        Approx(0.25 * std::sqrt(scores.cluster_ratio(0)) * 0.64).epsilon(1e-12));
  CHECK(scores.weight(1) == Approx(0.25 * std::sqrt(scores.cluster_ratio(1))).epsilon(1e-12));
}

TEST_CASE("a box just inside a doorway is picked from the doorway, its one reachable side",
          "[phase2][search][lattice]") {
  // The box stands in the lower room right behind the doorway; the agent is up and to the left,
  // so the side facing it (west), the bottom one and random touch points lie in the closed
  // room, the east one in the fence. Phase II's pick
  // plans once tried the facing side and two random ones, and declared such a box unreachable
  // (a generated Rooms scene failed so: every node of the forest dropped).
  const Scene scene = test::lattice_scene("doorway-pick", {"A......",
                                                           "..O....",
                                                           ".......",
                                                           "######.",
                                                           "......B",
                                                           ".......",
                                                           "..G...."});
  World world(scene);
  const int box = scene.body_index(scene.movable_obstacles.front());
  const Vec2 doorway = world.body_position(box) + Vec2(0.0, 0.3);
  const SegmanParameters params = reachability_parameters(SegmanParameters{});
  for (const std::uint64_t seed : {1, 2, 3, 4, 5, 6, 7, 8}) {
    std::mt19937_64 rng(seed);
    const PickPlan pick = find_pick_plan_if_approachable(world, scene.agent.position, box,
                                                         params, rng, Deadline(30.0));
    INFO("seed " << seed << ": " << pick.reason);
    REQUIRE(pick.found);
    // The grasp is on the doorway side: within 0.1 m of the doorway cell's centre.
    CHECK((pick.agent_path.back() - doorway).norm() < 0.1);
  }
}

TEST_CASE("a stuck place a box crowds is cleared by moving the box away, not by a route around it",
          "[phase2][search][lattice]") {
  // The goal object must go up through the one doorway; Phase I got it stuck at the doorway's
  // exit, where the box right above left the agent no way round it. The 0.2 m blocker at the exit
  // (-0.15, 0) seals the doorway (walls at x = -0.3 and 0 up to y = -0.15), so no object path
  // avoids it. The box's bottom face (y = 0.21) is 0.11 m from the disc inscribed in the blocker
  // (radius 0.1), closer than the agent's diameter (0.27): it crowds the stuck place.
  const Scene scene = test::lattice_scene("crowded-stuck-place", {"......",
                                                                  "..B..G",
                                                                  "......",
                                                                  "##.###",
                                                                  "A.O..."});
  World world(scene);
  const int box = scene.body_index(scene.movable_obstacles.front());
  REQUIRE((world.body_position(box) - Vec2(-0.15, 0.3)).norm() < 1e-9);
  const SegmanParameters params;
  const std::vector<RoundedBox> stuck{RoundedBox{Vec2(-0.15, 0.0), Vec2(0.2, 0.2), 0.0}};
  const BlockedPathQuery query(world, Blockage(BlockedPath::GoalObjectToGoal, stuck), params);
  CHECK(query.initially_crowding() == body_bit(box));
  std::mt19937_64 rng(3);
  const Vec2 agent = scene.agent.position;
  const Deadline none(0.0);
  // Elimination: nothing removed, the doorway stays sealed; the crowding box removed, the route
  // through the stuck place counts.
  CHECK_FALSE(query.path_with_removed(agent, {}, rng, none).found);
  CHECK(query.path_with_removed(agent, {box}, rng, none).found);
  CHECK(query.clearance(agent, rng, none) == PathClearance::Blocked);
  // One cell to the right, the box still crowds it (0.21 m along both axes from the blocker's
  // centre: 0.30 - 0.1 = 0.20 m < 0.27 m).
  world.set_body_position(box, Vec2(0.15, 0.3));
  CHECK(query.bodies_crowding_stuck_places() == body_bit(box));
  CHECK(query.clearance(agent, rng, none) == PathClearance::Blocked);
  // In the top-left corner (0.62 m away) it leaves room: cleared through the stuck place.
  world.set_body_position(box, Vec2(-0.75, 0.6));
  CHECK(query.bodies_crowding_stuck_places() == 0);
  CHECK(query.clearance(agent, rng, none) == PathClearance::RoomAtStuckPlaces);

  // A stuck place no obstacle crowds keeps the old rule: only a route around it clears.
  const BlockedPathQuery uncrowded(world, Blockage(BlockedPath::GoalObjectToGoal, stuck), params);
  CHECK(uncrowded.initially_crowding() == 0);
  CHECK_FALSE(uncrowded.path_with_removed(agent, {box}, rng, none).found);
  CHECK(uncrowded.clearance(agent, rng, none) == PathClearance::Blocked);
}
