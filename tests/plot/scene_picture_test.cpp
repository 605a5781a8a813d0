// Scene and plan pictures: pixels at the world positions worked out by hand for Corner.
//
// Corner (scenes/corner.json): arena [-2.05, 2.05]^2, outer walls 0.1 m thick centred on
// x, y = +-2, agent r = 0.2 at the origin, goal object 0.3 x 0.3 at (1.6, -1.6), goal 0.2 x 0.2 at
// (-1.6, 1.6). At 100 px/m without a title the picture is 410 x 410 and the world point (x, y)
// lies in pixel (floor(100 (x + 2.05)), floor(100 (2.05 - y))).
#include "manipulation_plan/corner_plans.hpp"
#include "plot/scene_picture.hpp"
#include "plot_test_support.hpp"
#include "scene/input_error.hpp"

#include <catch2/catch.hpp>

#include <cstdlib>

using namespace segman;
using namespace segman::plot;
using segman::plot_test::describe;
using segman::plot_test::near_colour;
using segman::plot_test::pixel_at;

namespace {

ScenePictureOptions untitled() {
  ScenePictureOptions options;
  options.title = false;
  return options;
}

}  // namespace

TEST_CASE("scene picture: Corner at 100 px/m has its walls, goal, bodies and floor where the "
          "world puts them, with DISPLAY unset") {
  Renderer& renderer = plot_test::shared_renderer();
  REQUIRE(std::getenv("DISPLAY") == nullptr);
  const Scene scene = segman::test::corner_scene();
  const SceneStyle& style = renderer.parameters().scene;
  REQUIRE(style.pixels_per_metre == 100.0);

  const Image image = renderer.render(
      scene_picture(scene, nullptr, renderer.parameters(), renderer.fonts(), untitled()));
  CHECK(image.width() == 410);
  CHECK(image.height() == 410);

  const auto check = [&](double px, double py, Rgba expected) {
    INFO("pixel (" << px << ", " << py << ") is " << describe(pixel_at(image, px, py))
                   << ", expected " << describe(expected));
    CHECK(near_colour(pixel_at(image, px, py), expected));
  };
  check(405, 205, style.wall);         // outwall_back, centre (2.0, 0.0)
  check(205, 405, style.wall);         // outwall_right, centre (0.0, -2.0)
  check(45, 45, style.goal);           // goal centre (-1.6, 1.6)
  check(365, 365, style.goal_object);  // goal object centre (1.6, -1.6)
  check(205, 205, style.agent);        // agent centre (0, 0)
  check(305, 105, style.floor);        // free floor at (1.0, 1.0)
  check(205 + 23, 205, style.floor);   // just outside the agent disc and its rim: (0.23, 0)
  check(205 + 19, 205, style.agent);   // just inside it: (0.19, 0)
}

TEST_CASE("scene picture: in a multi-object scene each goal object and its goal share a colour") {
  Renderer& renderer = plot_test::shared_renderer();
  Scene scene = segman::test::corner_scene();
  // A second goal object 0.3 x 0.3 at (-1.0, -1.0), its goal at (1.0, 1.0).
  scene.bodies.push_back(Body{"obj2", Vec2(-1.0, -1.0),
                              {NamedBox{"obj2", RoundedBox{Vec2::Zero(), Vec2(0.3, 0.3), 0.02}}}});
  scene.more_goals.push_back({"obj2", Goal{"goal2", Vec2(1.0, 1.0), Vec2(0.2, 0.2)}});
  const SceneStyle& style = renderer.parameters().scene;
  REQUIRE(style.goal_objects.size() >= 2);
  const Image image = renderer.render(
      scene_picture(scene, nullptr, renderer.parameters(), renderer.fonts(), untitled()));
  const auto tint = [&](Rgba c) { return mix(c, Rgba::hex(0xFFFFFF), style.goal_tint); };
  CHECK(near_colour(pixel_at(image, 365, 365), style.goal_objects[0]));  // obj (1.6, -1.6)
  CHECK(near_colour(pixel_at(image, 45, 45), tint(style.goal_objects[0])));  // goal (-1.6, 1.6)
  CHECK(near_colour(pixel_at(image, 105, 305), style.goal_objects[1]));  // obj2 (-1.0, -1.0)
  CHECK(near_colour(pixel_at(image, 305, 105), tint(style.goal_objects[1])));  // goal2 (1, 1)
}

TEST_CASE("scene picture: the title band sits above the arena and shifts it down") {
  Renderer& renderer = plot_test::shared_renderer();
  const Scene scene = segman::test::corner_scene();
  const SceneStyle& style = renderer.parameters().scene;
  const Image image =
      renderer.render(scene_picture(scene, nullptr, renderer.parameters(), renderer.fonts()));
  CHECK(image.width() == 410);
  CHECK(image.height() == 410 + style.title_band_px);
  CHECK(near_colour(pixel_at(image, 205, 205 + style.title_band_px), style.agent));
  CHECK(near_colour(pixel_at(image, 45, 45 + style.title_band_px), style.goal));
  // The band holds dark text somewhere along its middle row.
  bool text_found = false;
  for (int x = 0; x < image.width(); ++x)
    text_found = text_found || colour_distance(image.pixel(x, style.title_band_px / 2),
                                               style.title_background) > 100;
  CHECK(text_found);
  CHECK(scene_title(scene) == "Corner \u00B7 initial configuration");
}

TEST_CASE("scene picture: the scale is a parameter") {
  Renderer& renderer = plot_test::shared_renderer();
  PlotParameters parameters = renderer.parameters();
  parameters.scene.pixels_per_metre = 40.0;
  const Scene scene = segman::test::corner_scene();
  const Drawing d = scene_picture(scene, nullptr, parameters, renderer.fonts(), untitled());
  CHECK(d.width() == 164);  // 4.1 m at 40 px/m
  CHECK(d.height() == 164);
  const Image image = renderer.render(d);
  CHECK(near_colour(pixel_at(image, 82, 82), parameters.scene.agent));          // (0, 0)
  CHECK(near_colour(pixel_at(image, 146, 146), parameters.scene.goal_object));  // (1.6, -1.6)
}

TEST_CASE("plan picture: Corner's two transfers are green arrows, the bodies in their final "
          "positions, the start faint") {
  Renderer& renderer = plot_test::shared_renderer();
  const Scene scene = segman::test::corner_scene();
  const Plan plan = segman::test::valid_corner_plan();
  const SceneStyle& style = renderer.parameters().scene;
  const Image image = renderer.render(
      scene_picture(scene, &plan, renderer.parameters(), renderer.fonts(), untitled()));

  // The goal object ends on the goal (-1.6, 1.6), the agent at (-1.25, 1.6). The last arrow's
  // tip covers the object's centre: look 0.14 m off the arrow's line, at (-1.5, 1.7).
  CHECK(near_colour(pixel_at(image, 55, 35), style.goal_object));
  CHECK(near_colour(pixel_at(image, 80, 45), style.agent));
  // Transfer 1 carries obj (1.6, -1.6) -> (0, 0): its arrow's middle is (0.8, -0.8).
  CHECK(near_colour(pixel_at(image, 285, 285), style.goal_object_move));
  // Transfer 2 carries obj (0, 0) -> (-1.6, 1.6): middle (-0.8, 0.8).
  CHECK(near_colour(pixel_at(image, 125, 125), style.goal_object_move));
  // Where obj started, a faint copy of it (the arrow's tail covers its centre, so look at its
  // corner region (1.7, -1.5)).
  CHECK(near_colour(pixel_at(image, 375, 355), mix(style.floor, style.goal_object,
                                                   style.ghost_opacity)));
  CHECK(near_colour(pixel_at(image, 305, 105), style.floor));
  CHECK(plan_title(scene, plan) == "Corner \u00B7 hand \u00B7 seed 7 \u00B7 <0.01 s \u00B7 2 PnP");
}

TEST_CASE("plan trace: Corner's plan moves the goal object twice and ends on the goal") {
  const Scene scene = segman::test::corner_scene();
  const Plan plan = segman::test::valid_corner_plan();
  const PlanTrace trace = trace_plan(scene, plan);
  REQUIRE(trace.moves.size() == 2);
  CHECK(trace.moves[0].goal_object);
  CHECK(trace.moves[0].from.isApprox(Vec2(1.6, -1.6)));
  CHECK(trace.moves[0].to.norm() < 1e-12);
  CHECK(trace.moves[1].to.isApprox(Vec2(-1.6, 1.6)));
  CHECK(trace.final_configuration.bodies[0].isApprox(Vec2(-1.6, 1.6)));
  CHECK(trace.final_configuration.agent.isApprox(Vec2(-1.25, 1.6)));
  // 3 + 2 + 5 + 2 points, the 3 shared segment ends counted once.
  CHECK(trace.agent_path.size() == 9);
  CHECK(agent_path_length(plan) == Approx(segman::test::valid_corner_plan_length()));
}

TEST_CASE("plan instant: halfway along the agent path the goal object is in its first transfer") {
  const Scene scene = segman::test::corner_scene();
  const Plan plan = segman::test::valid_corner_plan();
  const double total = segman::test::valid_corner_plan_length();
  // Transit 0 is |(1.6, -1)| + 0.25 long; transfer 1 goes (1.6, -1.25) -> (0, 0.35).
  const double transit0 = std::hypot(1.6, 1.0) + 0.25;
  const double along = (0.5 * total - transit0) / std::hypot(1.6, 1.6);
  const Vec2 agent = Vec2(1.6, -1.25) + along * Vec2(-1.6, 1.6);

  const PlanInstant half = plan_instant(scene, plan, 0.5);
  CHECK(half.carried_body == 0);
  CHECK(half.configuration.agent.isApprox(agent, 1e-9));
  CHECK(half.configuration.bodies[0].isApprox(agent + Vec2(0.0, -0.35), 1e-9));

  const PlanInstant start = plan_instant(scene, plan, 0.0);
  CHECK(start.configuration.agent.norm() < 1e-12);
  CHECK(start.configuration.bodies[0].isApprox(Vec2(1.6, -1.6)));
  const PlanInstant end = plan_instant(scene, plan, 1.0);
  CHECK(end.configuration.bodies[0].isApprox(Vec2(-1.6, 1.6)));
}

TEST_CASE("plan trace: a transfer of a body the scene lacks is an input error") {
  const Scene scene = segman::test::corner_scene();
  Plan plan = segman::test::valid_corner_plan();
  plan.segments[1].object = "obj9";
  CHECK_THROWS_AS(trace_plan(scene, plan), InputError);
  CHECK_THROWS_WITH(trace_plan(scene, plan), Catch::Contains("segments[1].object"));
}

TEST_CASE("PNG files: written and read back pixel for pixel") {
  Renderer& renderer = plot_test::shared_renderer();
  const Scene scene = segman::test::corner_scene();
  const Image image =
      renderer.render(scene_picture(scene, nullptr, renderer.parameters(), renderer.fonts()));
  plot_test::ScratchDir dir("png");
  write_png(image, dir.path / "corner.png");
  const Image back = read_png(dir.path / "corner.png");
  REQUIRE(back.width() == image.width());
  REQUIRE(back.height() == image.height());
  CHECK(std::equal(image.data(), image.data() + image.width() * image.height() * 4, back.data()));
  CHECK_THROWS_AS(write_png(image, dir.path / "missing-folder" / "x.png"), InputError);
  dir.write("not.png", "hello");
  CHECK_THROWS_AS(read_png(dir.path / "not.png"), InputError);
}
