// A scene seen from above at an exact metric scale, and a plan drawn on it (paper Fig. 6).
//
// Picture layout: an optional title band of SceneStyle::title_band_px on top, then the arena:
// world point (x, y) is at pixel (ppm (x - arena_min.x), top + ppm (arena_max.y - y)), so the
// picture is round(ppm * arena width) pixels wide, and a wall, the goal or the agent can be found
// at a computed pixel (the tests do exactly that).
//
// Initial picture: floor, goal (red), walls (brown), movable obstacles (white, dark outline),
// goal object (blue), agent (yellow). Plan picture: the same in the final configuration, the
// bodies' and the agent's initial positions faint, the agent's path as a thin line, one green
// arrow per transfer of the goal object and one turquoise arrow per obstacle relocation, each
// from where the carried body was picked up to where it was released.
#pragma once

#include "manipulation_plan/plan.hpp"
#include "plot/drawing.hpp"
#include "plot/fonts.hpp"
#include "plot/plan_trace.hpp"
#include "plot/plot_parameters.hpp"
#include "scene/scene.hpp"

#include <string>

namespace segman::plot {

/// World metres to picture pixels (see the file comment).
class SceneFrame {
 public:
  SceneFrame(const Scene& scene, double pixels_per_metre, int top_px = 0);

  Vec2 to_pixel(const Vec2& world) const;
  double to_pixels(double metres) const { return pixels_per_metre_ * metres; }
  double pixels_per_metre() const { return pixels_per_metre_; }
  int width() const { return width_; }
  /// The whole picture: title band and arena.
  int height() const { return top_ + arena_height_; }
  int top() const { return top_; }

 private:
  Vec2 arena_min_, arena_max_;
  double pixels_per_metre_;
  int top_;
  int width_, arena_height_;
};

/// Draws the parts of a scene picture; the picture functions below compose them.
class SceneDrawer {
 public:
  SceneDrawer(const Scene& scene, const SceneFrame& frame, const SceneStyle& style);

  const SceneFrame& frame() const { return frame_; }
  /// Floor, goal, walls, bodies and agent of `x`.
  void configuration(Drawing& d, const Configuration& x) const;
  void floor(Drawing& d) const;
  void goal(Drawing& d) const;
  /// The fill of goal object k (index into Scene::object_goals()): SceneStyle::goal_object in a
  /// single-object scene, entry k of SceneStyle::goal_objects in a multi-object one.
  Rgba goal_object_colour(std::size_t k) const;
  void walls(Drawing& d) const;
  /// Every body at its position in `x`; `only_moved_from` (if given) restricts to the bodies
  /// whose position differs from it. opacity < 1 draws them faint (mixed with the floor).
  void bodies(Drawing& d, const Configuration& x, double opacity = 1.0,
              const Configuration* only_moved_from = nullptr) const;
  void agent(Drawing& d, const Vec2& position, double opacity = 1.0) const;
  void agent_path(Drawing& d, const std::vector<Vec2>& path) const;
  void move_arrow(Drawing& d, const BodyMove& move) const;
  /// The outline of the world rectangle [min, max] (e.g. a LOG window).
  void world_rectangle(Drawing& d, const Vec2& min, const Vec2& max, double width_px,
                       Rgba colour) const;

 private:
  /// A shape with a dark rim: the rims (each box grown by the outline width) first, then the
  /// fills, each as one union, so touching parts of one body or touching walls show no inner
  /// border.
  void outlined(Drawing& d, const std::vector<RoundedBox>& boxes, Rgba fill, Rgba rim) const;
  double outline_m() const;
  Rgba faint(Rgba colour, double opacity) const;

  const Scene& scene_;
  SceneFrame frame_;
  SceneStyle style_;
};

struct ScenePictureOptions {
  bool title = true;
  /// Empty: scene_title() / plan_title().
  std::string title_text;
};

/// "Corner · initial configuration".
std::string scene_title(const Scene& scene);
/// "Corner · segman · seed 7 · 0.62 s · 2 PnP".
std::string plan_title(const Scene& scene, const Plan& plan);

/// The frame a scene picture with these options uses.
SceneFrame scene_picture_frame(const Scene& scene, const SceneStyle& style,
                               const ScenePictureOptions& options);
/// The initial configuration (plan == nullptr) or the plan's final configuration with its
/// arrows and path. `fonts` fits the title into the picture's width.
Drawing scene_picture(const Scene& scene, const Plan* plan, const PlotParameters& parameters,
                      const Fonts& fonts, const ScenePictureOptions& options = {});
/// One animation frame: the plan stopped after `fraction` of its agent path.
Drawing plan_frame_picture(const Scene& scene, const Plan& plan, double fraction,
                           const PlotParameters& parameters, const Fonts& fonts,
                           const ScenePictureOptions& options = {});

}  // namespace segman::plot
