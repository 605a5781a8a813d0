// Plan data model: PnP count and segment appending.
#include "corner_plans.hpp"

#include <catch2/catch.hpp>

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
