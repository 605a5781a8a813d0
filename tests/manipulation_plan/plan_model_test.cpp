// Plan data model: PnP count and segment appending.
#include "corner_plans.hpp"

#include <catch2/catch.hpp>

#include <cmath>

using namespace segman;
using segman::test::transfer;
using segman::test::transit;

TEST_CASE("pnp_count counts transfers only", "[plan]") {
  CHECK(Plan{}.pnp_count() == 0);
  CHECK(test::valid_corner_plan().pnp_count() == 2);
}

TEST_CASE("append merges consecutive transits and drops their shared point", "[plan]") {
  Plan plan;
  plan.append(transit({{0, 0}, {1, 0}}));
  plan.append(transit({{1, 0}, {1, 1}}));
  REQUIRE(plan.segments.size() == 1);
  CHECK(plan.segments[0].agent_path == std::vector<Vec2>{{0, 0}, {1, 0}, {1, 1}});

  // A transit that does not start at the previous end keeps all its points (the validator
  // reports the jump; append does not hide it).
  plan.append(transit({{2, 2}}));
  CHECK(plan.segments[0].agent_path.size() == 4);
}

TEST_CASE("append keeps transfers as separate segments", "[plan]") {
  Plan plan;
  plan.append(transit({{0, 0}, {1, 0}}));
  plan.append(transfer("obj", {0.35, 0}, {{1, 0}, {2, 0}}));
  plan.append(transfer("obj", {0.35, 0}, {{2, 0}, {3, 0}}));
  plan.append(transit({{3, 0}, {3, 1}}));
  REQUIRE(plan.segments.size() == 4);
  CHECK(plan.pnp_count() == 2);
  CHECK(plan.segments[1].object == "obj");
  CHECK(plan.segments[3].agent_path.front() == Vec2(3, 0));
}

TEST_CASE("plan lengths: the agent's, the goal object's and the obstacles' paths", "[plan]") {
  Scene scene;
  scene.goal_object = "obj";
  scene.bodies = {Body{"obj", Vec2(1.35, 0), {}}, Body{"obj1", Vec2(0, 2.35), {}}};
  Plan plan;
  plan.append(transit({{0, 0}, {0, 2}}));                       // 2 m
  plan.append(transfer("obj1", {0, 0.35}, {{0, 2}, {3, 2}, {3, 6}}));  // 3 + 4 m, obstacle
  plan.append(transit({{3, 6}, {1, 0}}));                       // sqrt(40) m
  plan.append(transfer("obj", {0.35, 0}, {{1, 0}, {1, 1.5}}));  // 1.5 m, goal object
  const PlanLengths lengths = plan_lengths(scene, plan);
  CHECK(lengths.agent_m == Approx(2 + 7 + std::sqrt(40.0) + 1.5));
  CHECK(lengths.object_m == Approx(1.5));
  CHECK(lengths.obstacle_m == Approx(7.0));
  CHECK(plan_lengths(scene, Plan{}).agent_m == 0.0);
}

TEST_CASE("configurations along a plan: carried bodies end at the last point plus the offset",
          "[plan]") {
  Scene scene;
  scene.agent.position = Vec2(0, 0);
  scene.bodies = {Body{"obj", Vec2(1.35, 0), {}}};
  Plan plan;
  plan.append(transit({{0, 0}, {1, 0}}));
  plan.append(transfer("obj", {0.35, 0}, {{1, 0}, {1, 2}}));
  const std::vector<Configuration> along = configurations_along(scene, plan);
  REQUIRE(along.size() == 3);
  CHECK(along[1].agent == Vec2(1, 0));
  CHECK(along[1].bodies[0] == Vec2(1.35, 0));
  CHECK(along[2].agent == Vec2(1, 2));
  CHECK((along[2].bodies[0] - Vec2(1.35, 2)).norm() < 1e-12);
}
