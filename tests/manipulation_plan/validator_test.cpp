// The independent plan validator on Corner: the hand-worked valid plan of corner_plans.hpp, and
// one hand-built broken plan per check, each rejected with the right violation.
#include "corner_plans.hpp"
#include "manipulation_plan/validator.hpp"
#include "world/world.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

using namespace segman;
using segman::test::transfer;
using segman::test::transit;
namespace kind = segman::violation_kind;

namespace {

Violation first_violation(const Scene& scene, const Plan& plan,
                          const ValidatorTolerances& tolerances = {}) {
  const ValidationResult result = validate_plan(scene, plan, tolerances);
  INFO(result.summary);
  REQUIRE_FALSE(result.valid);
  REQUIRE(result.first_violation.has_value());
  CHECK(result.summary == result.first_violation->message);
  return *result.first_violation;
}

/// A penetration that grows along a step is caught at the first interpolated point past the
/// tolerance: at most one interpolation step (1 cm) deeper than the tolerance (1 mm).
void check_caught_within_one_step(const Violation& v) {
  const ValidatorTolerances stated;
  CHECK(v.depth > stated.penetration);
  CHECK(v.depth <= stated.penetration + stated.interpolation_step + 1e-9);
}

/// Corner plus a listed movable obstacle `obj1` (0.3 x 0.3) at (-0.6, -0.8), clear of the valid
/// plan's path, and a body `crate` at (0.8, 0.8) that is movable in the scene but not listed.
Scene corner_with_obstacles() {
  Scene scene = test::corner_scene();
  const RoundedBox box{Vec2::Zero(), Vec2(0.3, 0.3), 0.02};
  scene.bodies.push_back(Body{"obj1", Vec2(-0.6, -0.8), {NamedBox{"obj1", box}}});
  scene.bodies.push_back(Body{"crate", Vec2(0.8, 0.8), {NamedBox{"crate", box}}});
  scene.movable_obstacles = {"obj1"};
  return scene;
}

}  // namespace

TEST_CASE("Corner has the geometry the hand-worked plans rely on", "[plan][validator]") {
  const Scene scene = test::corner_scene();
  const auto near = [](const Vec2& a, const Vec2& b) { return (a - b).norm() < 1e-9; };
  CHECK(near(scene.agent.position, Vec2(0, 0)));
  CHECK(scene.agent.radius == Approx(0.2));
  const Body& obj = scene.bodies.at(scene.goal_object_index());
  CHECK(near(obj.position, Vec2(1.6, -1.6)));
  REQUIRE(obj.parts.size() == 1);
  CHECK(near(obj.parts[0].box.size, Vec2(0.3, 0.3)));
  CHECK(near(scene.goal.center, Vec2(-1.6, 1.6)));
  CHECK(scene.movable_obstacles.empty());
  CHECK(scene.walls.size() == 4);  // the outer walls only, inner faces at +-1.95
}

TEST_CASE("the hand-worked Corner plan is valid", "[plan][validator]") {
  const Scene scene = test::corner_scene();
  const ValidationResult result = validate_plan(scene, test::valid_corner_plan());
  INFO(result.summary);
  CHECK(result.valid);
  CHECK_FALSE(result.first_violation.has_value());
  CHECK(result.pnp_count == 2);
  CHECK(result.path_length == Approx(test::valid_corner_plan_length()).epsilon(1e-12));
  CHECK(result.path_length == Approx(7.7622).margin(1e-4));
  CHECK_THAT(result.summary,
             Catch::StartsWith("4 segments, 2 PnP, agent path 7.762 m, goal object "));
}

TEST_CASE("ending within the goal tolerance is valid, beyond it is not", "[plan][validator]") {
  const Scene scene = test::corner_scene();
  Plan plan = test::valid_corner_plan();
  // Stop the last carry 1.5 cm short along x: obj ends at (-1.585, 1.6), inside the 2 cm.
  plan.segments[3].agent_path.back() = Vec2(-1.235, 1.6);
  CHECK(validate_plan(scene, plan).valid);

  // Stop it 5 cm short along both axes: obj ends at (-1.55, 1.55), 0.0707 m from the goal.
  plan.segments[3].agent_path.back() = Vec2(-1.2, 1.55);
  const Violation v = first_violation(scene, plan);
  CHECK(v.kind == kind::kGoalMissed);
  CHECK(v.segment == 3);
  CHECK(v.waypoint == 1);
  CHECK(v.bodies == "obj, goal");
  CHECK(v.depth == Approx(0.05 * std::sqrt(2.0)));
}

TEST_CASE("a multi-object scene is solved only when every goal object is at its own goal",
          "[plan][validator][multi]") {
  // Corner's plan places obj; obj1 becomes a second goal object with its goal where it already
  // lies, then 3 cm and 0.1 m away from it.
  Scene scene = corner_with_obstacles();
  scene.movable_obstacles.clear();
  scene.more_goals.push_back({"obj1", Goal{"goal1", Vec2(-0.6, -0.8), Vec2(0.2, 0.2)}});
  const Plan plan = test::valid_corner_plan();
  const ValidationResult placed = validate_plan(scene, plan);
  INFO(placed.summary);
  CHECK(placed.valid);
  CHECK_THAT(placed.summary, Catch::Contains("2 goal objects placed, the farthest "));

  scene.more_goals[0].goal.center = Vec2(-0.6, -0.77);
  Violation v = first_violation(scene, plan);
  CHECK(v.kind == kind::kGoalMissed);
  CHECK(v.bodies == "obj1, goal1");
  CHECK(v.depth == Approx(0.03));
  CHECK_THAT(v.message, Catch::Contains("goal object 'obj1' ends at (-0.6000, -0.8000)"));

  // The first goal object missed is named first: obj stopped 5 cm short, obj1 0.1 m away.
  scene.more_goals[0].goal.center = Vec2(-0.6, -0.7);
  Plan short_plan = plan;
  short_plan.segments[3].agent_path.back() = Vec2(-1.2, 1.55);
  v = first_violation(scene, short_plan);
  CHECK(v.bodies == "obj, goal");
}

TEST_CASE("a plan that does nothing misses the goal", "[plan][validator]") {
  const Violation v = first_violation(test::corner_scene(), Plan{});
  CHECK(v.kind == kind::kGoalMissed);
  CHECK(v.segment == -1);
  CHECK(v.depth == Approx(3.2 * std::sqrt(2.0)));
}

TEST_CASE("a segment through a wall is caught between free vertices", "[plan][validator]") {
  // Corner with a 5 cm thin wall across the agent's way at x = -1: both vertices of the transit
  // are 0.075 m clear of it, the straight line between them crosses it.
  Scene scene = test::corner_scene();
  scene.walls.push_back(NamedBox{"thin", RoundedBox{Vec2(-1.0, 0.0), Vec2(0.05, 1.0), 0.0}});
  const World world(scene);
  REQUIRE_FALSE(world.disc_collides(Vec2(-0.7, 0.0), 0.2));
  REQUIRE_FALSE(world.disc_collides(Vec2(-1.3, 0.0), 0.2));

  Plan plan;
  plan.segments = {transit({{0.0, 0.0}, {-0.7, 0.0}, {-1.3, 0.0}})};
  const Violation v = first_violation(scene, plan);
  CHECK(v.kind == kind::kPenetration);
  CHECK(v.segment == 0);
  CHECK(v.waypoint == 1);  // on the step from waypoint 1 to waypoint 2
  CHECK(v.bodies == "agent, wall 'thin'");
  // The face is at x = -0.975: the disc starts to overlap it at agent x = -0.775.
  check_caught_within_one_step(v);
  CHECK_THAT(v.message, Catch::StartsWith("segment 0 waypoint 1 +"));
  CHECK_THAT(v.message, Catch::Contains("agent penetrates wall 'thin' by"));

  // Same through an outer wall of Corner (out of the arena beyond): penetration comes first.
  plan.segments = {transit({{0.0, 0.0}, {-1.7, 0.0}, {-2.3, 0.0}})};
  const Violation outer = first_violation(test::corner_scene(), plan);
  CHECK(outer.kind == kind::kPenetration);
  CHECK(outer.bodies == "agent, wall 'outwall_front'");
}

TEST_CASE("a carried object through a wall is caught", "[plan][validator]") {
  // Grasp obj from the left (agent at (1.25, -1.6), offset (0.35, 0)), carry it up to y = -0.5,
  // then right to agent x = 1.5: the object's right face (x + 0.35 + 0.15) reaches 2.0, into
  // outwall_back (inner face 1.95), while the agent's disc stays clear (it reaches 1.7).
  Plan plan;
  plan.segments = {transit({{0.0, 0.0}, {1.25, -1.6}}),
                   transfer("obj", {0.35, 0.0}, {{1.25, -1.6}, {1.25, -0.5}, {1.5, -0.5}})};
  const Violation v = first_violation(test::corner_scene(), plan);
  CHECK(v.kind == kind::kPenetration);
  CHECK(v.segment == 1);
  CHECK(v.waypoint == 1);
  CHECK(v.bodies == "obj, wall 'outwall_back'");
  check_caught_within_one_step(v);
  CHECK_THAT(v.message, Catch::Contains("carried body 'obj' penetrates wall 'outwall_back' by"));
}

TEST_CASE("the agent is exempt from the body it carries, wherever it was",
          "[plan][validator]") {
  // Grasp obj from the left and push it 0.15 m right, to (1.75, -1.6): the agent's disc ends at
  // x = 1.6, 0.15 m deep in the footprint obj had at the grasp (left face 1.45) but just touching
  // the carried obj (left face 1.6). Neither the stale footprint nor the held body is an obstacle;
  // the plan only fails at its end, the object being nowhere near the goal.
  Plan plan;
  plan.segments = {transit({{0.0, 0.0}, {1.25, -1.6}}),
                   transfer("obj", {0.35, 0.0}, {{1.25, -1.6}, {1.4, -1.6}})};
  const Violation v = first_violation(test::corner_scene(), plan);
  CHECK(v.kind == kind::kGoalMissed);
  CHECK(v.depth == Approx((Vec2(1.75, -1.6) - Vec2(-1.6, 1.6)).norm()));
}

TEST_CASE("a teleport between segments is a discontinuity", "[plan][validator]") {
  const Scene scene = test::corner_scene();
  Plan plan = test::valid_corner_plan();
  plan.segments[2].agent_path.front() = Vec2(0.0, 0.45);  // released at (0, 0.35)
  const Violation v = first_violation(scene, plan);
  CHECK(v.kind == kind::kDiscontinuity);
  CHECK(v.segment == 2);
  CHECK(v.waypoint == 0);
  CHECK(v.depth == Approx(0.1));

  // A jump of one micrometre is still a jump (continuity tolerance 1e-6 m).
  plan = test::valid_corner_plan();
  plan.segments[3].agent_path.front() += Vec2(2e-6, 0.0);
  CHECK(first_violation(scene, plan).kind == kind::kDiscontinuity);
}

TEST_CASE("a plan must start at the agent's initial position", "[plan][validator]") {
  Plan plan = test::valid_corner_plan();
  plan.segments[0].agent_path.front() = Vec2(0.5, 0.0);
  const Violation v = first_violation(test::corner_scene(), plan);
  CHECK(v.kind == kind::kDiscontinuity);
  CHECK(v.segment == 0);
  CHECK(v.depth == Approx(0.5));
}

TEST_CASE("carrying an object without touching it is rejected", "[plan][validator]") {
  // The agent stops 0.25 m above obj (at (1.6, -1.0)) and "carries" it from there.
  Plan plan;
  plan.segments = {transit({{0.0, 0.0}, {1.6, -1.0}}),
                   transfer("obj", {0.0, -0.6}, {{1.6, -1.0}, {0.0, 0.6}})};
  const Violation v = first_violation(test::corner_scene(), plan);
  CHECK(v.kind == kind::kNoTouch);
  CHECK(v.segment == 1);
  CHECK(v.waypoint == 0);
  CHECK(v.bodies == "agent, body 'obj'");
  CHECK(v.depth == Approx(0.25).margin(1e-5));
}

TEST_CASE("grasping deep inside the object is a penetration", "[plan][validator]") {
  // The plan starts with a transfer, so no transit checked the agent against obj before.
  Scene scene = test::corner_scene();
  scene.agent.position = Vec2(1.6, -1.3);  // 0.05 m into obj's top face
  Plan plan;
  plan.segments = {transfer("obj", {0.0, -0.3}, {{1.6, -1.3}, {1.6, -1.2}})};
  const Violation v = first_violation(scene, plan);
  CHECK(v.kind == kind::kPenetration);
  CHECK(v.bodies == "agent, body 'obj'");
  CHECK(v.depth == Approx(0.05).margin(1e-5));
}

TEST_CASE("objects not carried never move", "[plan][validator]") {
  const Scene scene = test::corner_scene();

  SECTION("an offset that puts the object elsewhere than it lies") {
    // The agent touches obj's top face but claims to hold it 5 cm lower, at (1.6, -1.65).
    Plan plan = test::valid_corner_plan();
    plan.segments[1].offset = Vec2(0.0, -0.40);
    const Violation v = first_violation(scene, plan);
    CHECK(v.kind == kind::kObjectMoved);
    CHECK(v.segment == 1);
    CHECK(v.bodies == "obj");
    CHECK(v.depth == Approx(0.05));
  }
  SECTION("a second transfer picking the object up where it used to be") {
    // After segment 1 obj lies at (0, 0); the plan goes back to grasp it in its corner.
    Plan plan = test::valid_corner_plan();
    plan.segments.resize(2);
    plan.segments.push_back(
        transit({{0.0, 0.35}, {0.0, 0.45}, {0.45, 0.45}, {1.6, -1.0}, {1.6, -1.25}}));
    plan.segments.push_back(transfer("obj", {0.0, -0.35}, {{1.6, -1.25}, {1.0, -1.25}}));
    const Violation v = first_violation(scene, plan);
    CHECK(v.kind == kind::kObjectMoved);
    CHECK(v.segment == 3);
    CHECK(v.depth == Approx((Vec2(1.6, -1.6)).norm()));
  }
  SECTION("a body that is not listed as a movable obstacle") {
    const Scene with = corner_with_obstacles();
    Plan plan;
    plan.segments = {transit({{0.0, 0.0}, {0.8, 0.45}}),  // touch crate's bottom face
                     transfer("crate", {0.0, 0.35}, {{0.8, 0.45}, {0.5, 0.45}})};
    const Violation v = first_violation(with, plan);
    CHECK(v.kind == kind::kNotMovable);
    CHECK(v.segment == 1);
    CHECK(v.bodies == "crate");
  }
  SECTION("a body that does not exist") {
    Plan plan = test::valid_corner_plan();
    plan.segments[1].object = "ghost";
    const Violation v = first_violation(scene, plan);
    CHECK(v.kind == kind::kUnknownObject);
    CHECK(v.segment == 1);
  }
}

TEST_CASE("a release that overlaps another body is caught", "[plan][validator]") {
  // Carry obj (agent above it) up to y = -0.8 and left until its left face (x - 0.15) overlaps
  // obj1's right face (-0.6 + 0.15 = -0.45) by 3 cm: released at (-0.33, -0.8).
  const Scene scene = corner_with_obstacles();
  Plan plan;
  plan.segments = {transit({{0.0, 0.0}, {1.6, -1.0}, {1.6, -1.25}}),
                   transfer("obj", {0.0, -0.35}, {{1.6, -1.25}, {1.6, -0.45}, {-0.33, -0.45}})};

  SECTION("with the stated tolerances the carried body penetrates obj1 on its way") {
    const Violation v = first_violation(scene, plan);
    CHECK(v.kind == kind::kPenetration);
    CHECK(v.segment == 1);
    CHECK(v.waypoint == 1);
    CHECK(v.bodies == "obj, body 'obj1'");
    check_caught_within_one_step(v);
  }
  SECTION("with the penetration tolerance loosened to 5 cm the release itself is unstable") {
    // Isolates the stability check: the 3 cm overlap is now allowed along the path, but
    // released, Box2D pushes the two boxes apart by more than 1 mm.
    ValidatorTolerances loose;
    loose.penetration = 0.05;
    const Violation v = first_violation(scene, plan, loose);
    CHECK(v.kind == kind::kUnstable);
    CHECK(v.segment == 1);
    CHECK(v.waypoint == 2);
    CHECK(v.bodies == "obj");
  }
  SECTION("released touching obj1 without overlap, the release is stable") {
    // Left face at exactly -0.45: the plan gets past the release and only misses the goal.
    plan.segments[1].agent_path.back() = Vec2(-0.30, -0.45);
    const Violation v = first_violation(scene, plan);
    CHECK(v.kind == kind::kGoalMissed);
  }
}

TEST_CASE("leaving an unfenced arena is caught", "[plan][validator]") {
  // Corner without its outer walls: nothing to penetrate, but the arena ends at x = -2.05.
  Scene scene = test::corner_scene();
  scene.walls.clear();
  Plan plan;
  plan.segments = {transit({{0.0, 0.0}, {-1.9, 0.0}})};
  const Violation v = first_violation(scene, plan);
  CHECK(v.kind == kind::kOutOfArena);
  CHECK(v.bodies == "agent");
  check_caught_within_one_step(v);

  // A far but plausible waypoint ends the replay as soon as the agent leaves the arena; an absurd
  // one is reported as such (and could not make the interpolation loop endless).
  plan.segments = {transit({{0.0, 0.0}, {Plan::kMaxCoordinate, 0.0}})};
  CHECK(first_violation(scene, plan).kind == kind::kOutOfArena);
  plan.segments = {transit({{0.0, 0.0}, {1e300, 0.0}})};
  CHECK(first_violation(scene, plan).kind == kind::kBadCoordinate);
}

TEST_CASE("plans built in memory with holes are violations, not crashes", "[plan][validator]") {
  const Scene scene = test::corner_scene();
  Plan plan = test::valid_corner_plan();
  plan.segments[2].agent_path.clear();
  CHECK(first_violation(scene, plan).kind == kind::kEmptySegment);

  plan = test::valid_corner_plan();
  plan.segments[2].agent_path[2].y() = std::numeric_limits<double>::quiet_NaN();
  const Violation v = first_violation(scene, plan);
  CHECK(v.kind == kind::kBadCoordinate);
  CHECK(v.segment == 2);
  CHECK(v.waypoint == 2);

  ValidatorTolerances zero_step;
  zero_step.interpolation_step = 0.0;
  CHECK_THROWS_AS(validate_plan(scene, test::valid_corner_plan(), zero_step),
                  std::invalid_argument);
}

TEST_CASE("validate_continuation vets a piece of plan from a given state", "[plan][validator]") {
  const Scene scene = test::corner_scene();
  const Plan plan = test::valid_corner_plan();
  const std::vector<Segment> first_half(plan.segments.begin(), plan.segments.begin() + 2);
  const std::vector<Segment> second_half(plan.segments.begin() + 2, plan.segments.end());

  // From the initial state the first regrasp is fine although obj is not at the goal yet.
  const Configuration initial = scene.initial_configuration();
  const ValidationResult head = validate_continuation(scene, initial, first_half);
  INFO(head.summary);
  CHECK(head.valid);
  CHECK(head.pnp_count == 1);
  CHECK(head.summary == "2 segments, 1 PnP, agent path 4.4 m");

  // The second half continues from where the first left agent and object.
  Configuration middle = scene.initial_configuration();
  middle.agent = Vec2(0.0, 0.35);
  middle.bodies[scene.goal_object_index()] = Vec2(0.0, 0.0);
  CHECK(validate_continuation(scene, middle, second_half).valid);

  // ... but not from the initial state: the agent would jump, and obj is still in its corner.
  Violation v = *validate_continuation(scene, initial, second_half).first_violation;
  CHECK(v.kind == kind::kDiscontinuity);
  CHECK(v.segment == 0);
  Configuration wrong_object = scene.initial_configuration();
  wrong_object.agent = middle.agent;
  v = *validate_continuation(scene, wrong_object, second_half).first_violation;
  CHECK(v.kind == kind::kObjectMoved);
  CHECK(v.segment == 1);

  Configuration malformed;
  CHECK_THROWS_AS(validate_continuation(scene, malformed, second_half), std::invalid_argument);
}

namespace {

/// A plan whose only collision, `deepest` deep, lies between two samples of the edge from
/// waypoint 1 of `segment`: passed when only the samples are checked (it then only misses the
/// goal), rejected by the exact check as a penetration of `bodies` beyond the tolerance but not
/// beyond `deepest`.
Violation caught_between_samples(const Scene& scene, const Plan& plan, int segment, const std::string& bodies,
                                 double deepest) {
  ValidatorTolerances samples_only;
  samples_only.between_samples = 1.0;  // no refinement: what the validator checked before
  CHECK(first_violation(scene, plan, samples_only).kind == kind::kGoalMissed);
  const Violation v = first_violation(scene, plan);
  CHECK(v.kind == kind::kPenetration);
  CHECK(v.segment == segment);
  CHECK(v.waypoint == 1);
  CHECK(v.bodies == bodies);
  CHECK(v.depth > ValidatorTolerances{}.penetration);
  CHECK(v.depth <= deepest + 1e-6);
  return v;
}

/// Corner with a post: a disc wall of radius 0.01 m whose centre is q = 28.6 mm from the
/// upper-right core corner of the carried obj (core half extent 0.15 - 0.02) when the agent is at
/// M = (1.25, -1.5), along the diagonal (1, 1). Obj's rounded corner and the post are then
/// 28.6 - 30 = -1.40 mm apart; 4.99 mm either way along (1, -1) they are
/// sqrt(28.6^2 + 4.99^2) - 30 = -0.968 mm apart.
struct CornerClip {
  Scene scene = test::corner_scene();
  Plan plan;
  CornerClip() {
    const double q = 0.0286, half_edge = 0.00499;
    const Vec2 m(1.25, -1.5);
    const Vec2 corner = m + Vec2(0.35, 0.0) + Vec2(0.13, 0.13);
    const Vec2 diagonal = Vec2(1.0, 1.0).normalized(), along = Vec2(1.0, -1.0).normalized();
    scene.walls.push_back(NamedBox{"post", RoundedBox{corner + q * diagonal, Vec2(0.02, 0.02), 0.01}});
    // Grasp obj from the left, lift it 0.1 m to S, a 9.98 mm edge S -> E past the post, back.
    const Vec2 s = m - half_edge * along, e = m + half_edge * along;
    plan.task = "corner";
    plan.segments = {transit({{0.0, 0.0}, {1.25, -1.6}}),
                     transfer("obj", {0.35, 0.0}, {{1.25, -1.6}, s, e, {1.25, -1.6}})};
  }
};

}  // namespace

TEST_CASE("a carried object clipping a corner between two samples is caught", "[plan][validator]") {
  // The 9.98 mm edge S -> E has no point inside but its two ends (both 0.968 mm deep, within the
  // tolerance); its middle is 1.40 mm deep. The penetration exceeds 1 mm where the core corner is
  // less than 29 mm from the post: sqrt(29^2 - 28.6^2) = 4.80 mm either side of the middle.
  const CornerClip clip;
  const Violation v = caught_between_samples(clip.scene, clip.plan, 1, "obj, wall 'post'", 1.40e-3);
  CHECK_THAT(v.message, Catch::StartsWith("segment 1 waypoint 1 +"));
  CHECK_THAT(v.message, Catch::Contains("carried body 'obj' penetrates wall 'post' by 0.001"));
  // Found where the penetration first exceeds 1 mm: 0.19 mm past S for a point post, 0.17 mm
  // for this one (a rounded box of side 0.02 and radius 0.01 keeps a core of 10 um half side,
  // world_parameters.hpp, which reaches 4 um farther along the diagonal).
  const double along = std::stod(v.message.substr(std::string("segment 1 waypoint 1 +").size()));
  CHECK(along > 0.00016);
  CHECK(along < 0.00019);
}

TEST_CASE("the same clip 0.41 mm shallower passes: 1 mm means 1 mm", "[plan][validator]") {
  // The post 0.41 mm farther along the diagonal: the deepest point, the middle of the edge, is
  // 30 - (28.6 + 0.41) = 0.99 mm deep, within the tolerance; the refinement had to look there.
  CornerClip clip;
  clip.scene.walls.back().box.center += 0.00041 * Vec2(1.0, 1.0).normalized();
  const Violation v = first_violation(clip.scene, clip.plan);
  CHECK(v.kind == kind::kGoalMissed);  // nothing but the goal: the clip itself is allowed
  const ValidationResult result = validate_plan(clip.scene, clip.plan);
  CHECK(result.points_refined > 0);
}

TEST_CASE("the agent disc grazing a post between two samples is caught", "[plan][validator]") {
  // A 9.98 mm transit edge S -> E past a disc wall of radius 0.01 m whose centre is
  // q = 0.21 - 1.02 mm from the edge's middle M: 1.02 mm deep there, and
  // 0.21 - sqrt(q^2 + 4.99 mm^2) = 0.960 mm deep at both samples.
  Scene scene = test::corner_scene();
  const Vec2 m(0.3, 0.3);
  const double q = 0.21 - 0.00102, half_edge = 0.00499;
  scene.walls.push_back(NamedBox{"post", RoundedBox{m + Vec2(0.0, q), Vec2(0.02, 0.02), 0.01}});
  Plan plan;
  plan.task = "corner";
  plan.segments = {transit({{0.0, 0.0}, m - Vec2(half_edge, 0.0), m + Vec2(half_edge, 0.0), {0.0, 0.0}})};
  const Violation v = caught_between_samples(scene, plan, 0, "agent, wall 'post'", 1.02e-3);
  CHECK_THAT(v.message, Catch::Contains("agent penetrates wall 'post' by 0.001"));
}

namespace {

/// The agent's 9.98 mm transit edge S -> E of the disc-post case above, past a post whose lowest
/// point P is q = r + skin - 1.02 mm above the edge's middle M = (0.3, 0.3): the agent disc
/// (r = 0.2) is 1.02 mm deep at M and sqrt(q^2 + 4.99 mm^2) - (r + skin) = -0.958 mm at both
/// samples (P is the nearest feature all along the path: the agent stays in its vertex region).
Plan graze_plan() {
  const Vec2 m(0.3, 0.3);
  const double half_edge = 0.00499;
  Plan plan;
  plan.task = "corner";
  plan.segments = {transit({{0.0, 0.0}, m - Vec2(half_edge, 0.0), m + Vec2(half_edge, 0.0), {0.0, 0.0}})};
  return plan;
}

constexpr double kGrazeDepth = 1.02e-3;

}  // namespace

TEST_CASE("the agent grazing a turned box's corner between two samples is caught", "[plan][validator][planar]") {
  // A sharp 0.02 x 0.02 square turned by 45 degrees: its lowest corner is 0.01 sqrt 2 below its
  // centre.
  Scene scene = test::corner_scene();
  const double q = 0.2 - kGrazeDepth;
  const Vec2 centre = Vec2(0.3, 0.3 + q + 0.01 * std::sqrt(2.0));
  scene.walls.push_back(NamedBox{"post", RoundedBox{centre, Vec2(0.02, 0.02), 0.0, std::acos(-1.0) / 4}});
  const Violation v = caught_between_samples(scene, graze_plan(), 0, "agent, wall 'post'", kGrazeDepth);
  CHECK_THAT(v.message, Catch::Contains("agent penetrates wall 'post' by 0.001"));
}

TEST_CASE("the agent grazing a disc wall between two samples is caught", "[plan][validator][planar]") {
  Scene scene = test::corner_scene();
  const double radius = 0.01;
  scene.walls.push_back(NamedBox{"post", make_disc(Vec2(0.3, 0.3 + 0.2 + radius - kGrazeDepth), radius)});
  const Violation v = caught_between_samples(scene, graze_plan(), 0, "agent, wall 'post'", kGrazeDepth);
  CHECK_THAT(v.message, Catch::Contains("agent penetrates wall 'post' by 0.001"));
}

TEST_CASE("the agent grazing a polygon's vertex through its skin between two samples is caught",
          "[plan][validator][planar]") {
  // A triangle with its lowest vertex at its frame's origin, edges rising at 45 degrees, skin 2 mm.
  Scene scene = test::corner_scene();
  const double skin = 0.002;
  const Vec2 vertex(0.3, 0.3 + 0.2 + skin - kGrazeDepth);
  scene.walls.push_back(NamedBox{"post", RoundedBox{vertex, Vec2::Zero(), skin, 0.0, ShapeKind::Polygon,
                                                    {Vec2(0.0, 0.0), Vec2(0.01, 0.01), Vec2(-0.01, 0.01)}}});
  const Violation v = caught_between_samples(scene, graze_plan(), 0, "agent, wall 'post'", kGrazeDepth);
  CHECK_THAT(v.message, Catch::Contains("agent penetrates wall 'post' by 0.001"));
}
