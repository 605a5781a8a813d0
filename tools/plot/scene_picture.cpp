#include "plot/scene_picture.hpp"

#include "plot/text_format.hpp"

#include "scene/shape_outline.hpp"

#include <algorithm>
#include <cmath>

namespace segman::plot {

SceneFrame::SceneFrame(const Scene& scene, double pixels_per_metre, int top_px)
    : arena_min_(scene.arena_min),
      arena_max_(scene.arena_max),
      pixels_per_metre_(pixels_per_metre),
      top_(top_px),
      width_(static_cast<int>(std::lround(pixels_per_metre * (scene.arena_max.x() -
                                                               scene.arena_min.x())))),
      arena_height_(static_cast<int>(
          std::lround(pixels_per_metre * (scene.arena_max.y() - scene.arena_min.y())))) {}

Vec2 SceneFrame::to_pixel(const Vec2& world) const {
  return Vec2(pixels_per_metre_ * (world.x() - arena_min_.x()),
              top_ + pixels_per_metre_ * (arena_max_.y() - world.y()));
}

SceneDrawer::SceneDrawer(const Scene& scene, const SceneFrame& frame, const SceneStyle& style)
    : scene_(scene), frame_(frame), style_(style) {}

double SceneDrawer::outline_m() const {
  return std::max(style_.outline_width_m, style_.min_outline_px / frame_.pixels_per_metre());
}

Rgba SceneDrawer::faint(Rgba colour, double opacity) const {
  // Mixed with the floor rather than translucent: a faint body's rim and fill then stack
  // without showing through each other.
  return opacity >= 1.0 ? colour : mix(style_.floor, colour, opacity);
}

void SceneDrawer::outlined(Drawing& d, const std::vector<RoundedBox>& boxes, Rgba fill,
                           Rgba rim) const {
  const double grow = outline_m();
  const auto pieces = [&](double by) {
    std::vector<Polygon> out;
    for (const RoundedBox& box : boxes) {
      Polygon polygon;
      if (box.kind == ShapeKind::Box && box.angle == 0.0) {
        polygon = rounded_rectangle(box.center, box.size + Vec2::Constant(2.0 * by), box.corner_radius + by,
                                    style_.corner_segments_per_quarter);
      } else {  // a turned box, a disc or a polygon as it is, its skin grown by `by`
        RoundedBox outline = box;
        outline.corner_radius += by;
        if (outline.kind != ShapeKind::Polygon) outline.size += Vec2::Constant(2.0 * by);
        polygon = shape_outline(outline, std::max(1, style_.corner_segments_per_quarter));
      }
      for (Vec2& p : polygon) p = frame_.to_pixel(p);
      out.push_back(std::move(polygon));
    }
    return out;
  };
  d.fill_union(pieces(grow), rim);
  d.fill_union(pieces(0.0), fill);
}

void SceneDrawer::floor(Drawing& d) const {
  d.fill_convex(rectangle(frame_.to_pixel(scene_.arena_min), frame_.to_pixel(scene_.arena_max)),
                style_.floor);
}

void SceneDrawer::goal(Drawing& d) const {
  const std::vector<ObjectGoal> goals = scene_.object_goals();
  for (std::size_t k = 0; k < goals.size(); ++k) {
    const Goal& g = goals[k].goal;
    const Vec2 half = 0.5 * g.size;
    const Rgba colour = goals.size() == 1
                            ? style_.goal
                            : mix(goal_object_colour(k), Rgba::hex(0xFFFFFF), style_.goal_tint);
    if (g.angle == 0.0) {
      d.fill_convex(rectangle(frame_.to_pixel(g.center - half), frame_.to_pixel(g.center + half)), colour);
    } else {  // a turned goal region: its four corners
      Polygon corners = core_vertices(goal_region(g));
      for (Vec2& p : corners) p = frame_.to_pixel(p);
      d.fill_convex(corners, colour);
    }
  }
}

Rgba SceneDrawer::goal_object_colour(std::size_t k) const {
  if (scene_.more_goals.empty() || style_.goal_objects.empty()) return style_.goal_object;
  return style_.goal_objects[k % style_.goal_objects.size()];
}

void SceneDrawer::walls(Drawing& d) const {
  std::vector<RoundedBox> boxes;
  for (const NamedBox& wall : scene_.walls) boxes.push_back(wall.box);
  if (!boxes.empty()) outlined(d, boxes, style_.wall, style_.wall_outline);
}

void SceneDrawer::bodies(Drawing& d, const Configuration& x, double opacity,
                         const Configuration* only_moved_from) const {
  const std::vector<ObjectGoal> goals = scene_.object_goals();
  for (std::size_t i = 0; i < scene_.bodies.size(); ++i) {
    if (only_moved_from && only_moved_from->bodies[i] == x.bodies[i]) continue;
    std::vector<RoundedBox> parts;
    for (const NamedBox& part : scene_.bodies[i].parts) parts.push_back(part_at(part, x.bodies[i]));
    const auto goal = std::find_if(goals.begin(), goals.end(), [&](const ObjectGoal& g) {
      return g.object == scene_.bodies[i].name;
    });
    const bool is_goal_object = goal != goals.end();
    const Rgba fill = is_goal_object
                          ? goal_object_colour(static_cast<std::size_t>(goal - goals.begin()))
                          : style_.obstacle;
    outlined(d, parts, faint(fill, opacity),
             faint(is_goal_object ? style_.goal_object_outline : style_.obstacle_outline,
                   opacity));
  }
}

void SceneDrawer::agent(Drawing& d, const Vec2& position, double opacity) const {
  const Vec2 centre = frame_.to_pixel(position);
  const double radius = frame_.to_pixels(scene_.agent.radius);
  d.fill_convex(disc(centre, radius + frame_.to_pixels(outline_m()), style_.disc_segments),
                faint(style_.agent_outline, opacity));
  d.fill_convex(disc(centre, radius, style_.disc_segments), faint(style_.agent, opacity));
}

void SceneDrawer::agent_path(Drawing& d, const std::vector<Vec2>& path) const {
  Polygon pixels;
  pixels.reserve(path.size());
  for (const Vec2& p : path) pixels.push_back(frame_.to_pixel(p));
  d.stroke(pixels, style_.agent_path_width_px, style_.agent_path);
}

void SceneDrawer::move_arrow(Drawing& d, const BodyMove& move) const {
  const auto shape = arrow_shape(frame_.to_pixel(move.from), frame_.to_pixel(move.to),
                                 frame_.to_pixels(style_.arrow_shaft_width_m),
                                 frame_.to_pixels(style_.arrow_head_length_m),
                                 frame_.to_pixels(style_.arrow_head_width_m),
                                 style_.arrow_head_max_fraction);
  if (!shape) return;
  d.fill_union({grow_convex(shape->shaft, style_.arrow_outline_px),
                grow_convex(shape->head, style_.arrow_outline_px)},
               style_.arrow_outline);
  d.fill_union({shape->shaft, shape->head},
               move.goal_object ? style_.goal_object_move : style_.obstacle_relocation);
}

void SceneDrawer::world_rectangle(Drawing& d, const Vec2& min, const Vec2& max, double width_px,
                                  Rgba colour) const {
  d.stroke(rectangle(frame_.to_pixel(min), frame_.to_pixel(max)), width_px, colour,
           /*closed=*/true);
}

void SceneDrawer::configuration(Drawing& d, const Configuration& x) const {
  floor(d);
  goal(d);
  walls(d);
  bodies(d, x);
  agent(d, x.agent);
}

std::string scene_title(const Scene& scene) {
  return (scene.paper_name.empty() ? scene.task : scene.paper_name) + " \u00B7 initial configuration";
}

std::string plan_title(const Scene& scene, const Plan& plan) {
  const std::string name = scene.paper_name.empty() ? scene.task : scene.paper_name;
  return name + " \u00B7 " + plan.planner + " \u00B7 seed " + std::to_string(plan.seed) +
         " \u00B7 " + format_seconds(plan.planning_time_s) + " \u00B7 " +
         std::to_string(plan.pnp_count()) + " PnP";
}

SceneFrame scene_picture_frame(const Scene& scene, const SceneStyle& style,
                               const ScenePictureOptions& options) {
  return SceneFrame(scene, style.pixels_per_metre, options.title ? style.title_band_px : 0);
}

namespace {

/// The title band: the text centred in it, shrunk until it fits the picture's width.
void title_band(Drawing& d, const std::string& text, const SceneStyle& style,
                const TextStyle& text_style, const Fonts& fonts) {
  d.fill_convex(rectangle(Vec2(0, 0), Vec2(d.width(), style.title_band_px)),
                style.title_background);
  constexpr double kMinimumSize = 8.0;  // below this DejaVu stops being legible
  const double padding = 0.5 * style.title_band_px;
  double size = style.title_font_px;
  while (size > kMinimumSize && fonts.width(text, size, true) > d.width() - padding) size -= 0.5;
  d.add(Label{text, Vec2(0.5 * d.width(), 0.5 * style.title_band_px), size, text_style.colour,
              HAlign::Centre, VAlign::Middle, true, false});
}

Drawing blank_picture(const SceneFrame& frame, const PlotParameters& parameters) {
  return Drawing(frame.width(), frame.height(), parameters.scene.title_background);
}

}  // namespace

Drawing scene_picture(const Scene& scene, const Plan* plan, const PlotParameters& parameters,
                      const Fonts& fonts, const ScenePictureOptions& options) {
  const SceneFrame frame = scene_picture_frame(scene, parameters.scene, options);
  const SceneDrawer draw(scene, frame, parameters.scene);
  Drawing d = blank_picture(frame, parameters);
  const Configuration initial = scene.initial_configuration();
  if (!plan) {
    draw.configuration(d, initial);
  } else {
    const PlanTrace trace = trace_plan(scene, *plan);
    draw.floor(d);
    draw.goal(d);
    draw.walls(d);
    draw.bodies(d, initial, parameters.scene.ghost_opacity, &trace.final_configuration);
    if (trace.final_configuration.agent != initial.agent)
      draw.agent(d, initial.agent, parameters.scene.ghost_opacity);
    draw.agent_path(d, trace.agent_path);
    draw.bodies(d, trace.final_configuration);
    draw.agent(d, trace.final_configuration.agent);
    for (const BodyMove& move : trace.moves) draw.move_arrow(d, move);
  }
  if (options.title) {
    const std::string text = !options.title_text.empty() ? options.title_text
                             : plan                      ? plan_title(scene, *plan)
                                                         : scene_title(scene);
    title_band(d, text, parameters.scene, parameters.text, fonts);
  }
  return d;
}

Drawing plan_frame_picture(const Scene& scene, const Plan& plan, double fraction,
                           const PlotParameters& parameters, const Fonts& fonts,
                           const ScenePictureOptions& options) {
  const SceneFrame frame = scene_picture_frame(scene, parameters.scene, options);
  const SceneDrawer draw(scene, frame, parameters.scene);
  Drawing d = blank_picture(frame, parameters);
  const PlanInstant instant = plan_instant(scene, plan, fraction);
  draw.floor(d);
  draw.goal(d);
  draw.walls(d);
  draw.agent_path(d, instant.travelled);
  draw.bodies(d, instant.configuration);
  draw.agent(d, instant.configuration.agent);
  if (options.title) {
    const std::string text = !options.title_text.empty() ? options.title_text
                                                         : plan_title(scene, plan);
    title_band(d, text, parameters.scene, parameters.text, fonts);
  }
  return d;
}

}  // namespace segman::plot
