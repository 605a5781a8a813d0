#include "scene/scene_validation.hpp"

#include "scene/input_error.hpp"
#include "scene/scene_json.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>
#include <string_view>

namespace segman {
namespace {

std::string format_number(double x) {
  std::ostringstream os;
  os << x;
  return os.str();
}

/// Whether `text` is well-formed UTF-8 (no overlong form, surrogate or code point past U+10FFFF):
/// the only text a JSON scene can hold. Names from a rai file are raw bytes until checked here.
bool valid_utf8(std::string_view text) {
  std::size_t i = 0;
  while (i < text.size()) {
    const auto c = static_cast<unsigned char>(text[i]);
    std::size_t n = 0;
    char32_t code = 0, least = 0;
    if (c < 0x80) {
      ++i;
      continue;
    } else if ((c & 0xE0) == 0xC0) {
      n = 1, code = c & 0x1F, least = 0x80;
    } else if ((c & 0xF0) == 0xE0) {
      n = 2, code = c & 0x0F, least = 0x800;
    } else if ((c & 0xF8) == 0xF0) {
      n = 3, code = c & 0x07, least = 0x10000;
    } else {
      return false;
    }
    for (std::size_t k = 1; k <= n; ++k) {
      if (i + k >= text.size()) return false;
      const auto next = static_cast<unsigned char>(text[i + k]);
      if ((next & 0xC0) != 0x80) return false;
      code = (code << 6) | (next & 0x3F);
    }
    if (code < least || code > 0x10FFFF || (code >= 0xD800 && code <= 0xDFFF)) return false;
    i += n + 1;
  }
  return true;
}

/// Whether well-formed UTF-8 `text` holds a control character: C0 (newline, tab, escape, ...),
/// DEL, or C1 (U+0080 to U+009F, which some terminals read as escape sequences).
bool has_control_character(std::string_view text) {
  for (std::size_t i = 0; i < text.size(); ++i) {
    const auto c = static_cast<unsigned char>(text[i]);
    if (c < 0x20 || c == 0x7F) return true;
    if (c == 0xC2 && i + 1 < text.size() && static_cast<unsigned char>(text[i + 1]) <= 0x9F)
      return true;
  }
  return false;
}

/// Applies the rules to one scene; `file` and `limits` are shared by every check.
class SceneValidator {
 public:
  SceneValidator(const std::string& file, const SceneLimits& limits)
      : file_(file), limits_(limits) {}

  void run(const Scene& scene) {
    check_counts(scene);
    check_metadata(scene);
    check_arena(scene);
    for (std::size_t i = 0; i < scene.walls.size(); ++i) check_wall(scene.walls[i], i);
    check_agent(scene.agent);
    for (std::size_t i = 0; i < scene.bodies.size(); ++i) check_body(scene.bodies[i], i);
    const std::vector<ObjectGoal> goals = scene.object_goals();
    for (std::size_t k = 0; k < goals.size(); ++k) check_goal(goals[k].goal, goal_path(scene, k));
    check_names(scene);
    check_references(scene);
  }

 private:
  [[noreturn]] void fail(const std::string& field, const std::string& problem) const {
    throw InputError(file_, field, problem);
  }

  void check_number(double x, const std::string& field, const std::string& what) const {
    if (!std::isfinite(x)) fail(field, what + " is not a finite number");
    if (std::abs(x) > limits_.max_magnitude)
      fail(field, what + " has magnitude " + format_number(std::abs(x)) + " m, more than " +
                      format_number(limits_.max_magnitude) + " m (absurd)");
  }

  void check_point(const Vec2& p, const std::string& field, const std::string& what) const {
    check_number(p.x(), field, what + " x");
    check_number(p.y(), field, what + " y");
  }

  void check_extent(const Vec2& size, const std::string& field, const std::string& what) const {
    check_point(size, field, what);
    if (size.x() <= 0.0 || size.y() <= 0.0)
      fail(field, what + " must be positive, got [" + format_number(size.x()) + ", " +
                      format_number(size.y()) + "]");
  }

  void check_name(const std::string& name, const std::string& field) const {
    if (name.empty()) fail(field, "empty name");
    check_text(name, field);
  }

  /// Every text of a scene is echoed (inspect, a run's result line, tables, messages): it must
  /// be one line of printable characters, so that no consumer has to escape it.
  void check_text(const std::string& text, const std::string& field) const {
    if (!valid_utf8(text)) fail(field, "not valid UTF-8: " + quote(text));
    if (has_control_character(text))
      fail(field, "control character in " + quote(text) +
                      " (names and labels are one line of printable text)");
  }

  /// A shape given in world coordinates: numbers, extents, radii, polygon, inside the arena.
  void check_world_box(const RoundedBox& box, const std::string& path,
                       const std::string& what) const {
    check_point(box.center, path + ".center", what + " center");
    check_angle(box.angle, path + ".angle", what);
    switch (box.kind) {
      case ShapeKind::Box:
        check_extent(box.size, path + ".size", what + " size");
        check_corner_radius(box, path + ".corner_radius", what);
        break;
      case ShapeKind::Disc:
        check_number(box.corner_radius, path + ".radius", what + " radius");
        if (box.corner_radius <= 0.0)
          fail(path + ".radius", what + " radius must be positive, got " + format_number(box.corner_radius));
        break;
      case ShapeKind::Polygon:
        check_polygon(box, path, what);
        break;
    }
    const Bounds bounds = shape_bounds(box);
    check_inside_arena(bounds.lower, bounds.upper, path, what);
  }

  void check_angle(double angle, const std::string& field, const std::string& what) const {
    if (!std::isfinite(angle)) fail(field, what + " angle is not a finite number");
    if (std::abs(angle) > limits_.max_angle_magnitude)
      fail(field, what + " angle has magnitude " + format_number(std::abs(angle)) + " rad, more than " +
                      format_number(limits_.max_angle_magnitude) + " rad (absurd)");
  }

  /// A convex polygon: 3 to max_polygon_vertices finite vertices, counter-clockwise, every turn
  /// strictly to the left and once around (a star whose turns are all left winds twice or more).
  void check_polygon(const RoundedBox& box, const std::string& path, const std::string& what) const {
    const std::string field = path + ".vertices";
    const std::vector<Vec2>& v = box.vertices;
    if (v.size() < 3) fail(field, what + " has " + std::to_string(v.size()) + " vertices, a polygon needs at least 3");
    if (v.size() > limits_.max_polygon_vertices)
      fail(field, std::to_string(v.size()) + " vertices, more than the " +
                      std::to_string(limits_.max_polygon_vertices) +
                      " a polygon may have (SceneLimits::max_polygon_vertices)");
    for (std::size_t k = 0; k < v.size(); ++k)
      check_point(v[k], field + "[" + std::to_string(k) + "]", what + " vertex");
    const std::string skin = path + ".skin_radius";
    check_number(box.corner_radius, skin, what + " skin radius");
    if (box.corner_radius < 0.0) fail(skin, what + " skin radius " + format_number(box.corner_radius) + " is negative");

    const std::size_t n = v.size();
    double twice_area = 0.0, scale = 0.0;
    for (std::size_t k = 0; k < n; ++k) {
      const Vec2& a = v[k];
      const Vec2& b = v[(k + 1) % n];
      twice_area += a.x() * b.y() - a.y() * b.x();
      scale = std::max(scale, (b - a).norm());
      if (a == b) fail(field, what + " repeats vertex " + std::to_string(k) + " (an edge of zero length)");
    }
    // Zero area relative to the polygon's size: collinear (or all but collinear) vertices.
    if (std::abs(twice_area) <= 1e-12 * scale * scale) fail(field, what + " has zero area (its vertices are collinear)");
    if (twice_area < 0.0) fail(field, what + " is clockwise; vertices must be counter-clockwise");
    double turning = 0.0;
    for (std::size_t k = 0; k < n; ++k) {
      const Vec2 e0 = v[(k + 1) % n] - v[k];
      const Vec2 e1 = v[(k + 2) % n] - v[(k + 1) % n];
      const double cross = e0.x() * e1.y() - e0.y() * e1.x();
      if (!(cross > 0.0))
        fail(field, what + " is not convex at vertex " + std::to_string((k + 1) % n) +
                        " (every turn must be to the left, counter-clockwise)");
      turning += std::atan2(cross, e0.dot(e1));
    }
    // A simple convex polygon turns exactly once around; each term is in (0, pi), so a
    // self-intersecting star turns by 4 pi or more.
    if (turning > 3.0 * std::acos(-1.0))
      fail(field, what + " is self-intersecting (its edges wind " +
                      std::to_string(static_cast<int>(std::lround(turning / (2.0 * std::acos(-1.0))))) +
                      " times around)");
  }

  void check_corner_radius(const RoundedBox& box, const std::string& field,
                           const std::string& what) const {
    const double r = box.corner_radius;
    check_number(r, field, what + " corner radius");
    if (r < 0.0) fail(field, what + " corner radius " + format_number(r) + " is negative");
    const double half_smallest = box.size.minCoeff() / 2;
    if (r > half_smallest)
      fail(field, what + " corner radius " + format_number(r) +
                      " exceeds half the smallest extent (" + format_number(half_smallest) + ")");
  }

  void check_inside_arena(const Vec2& lo, const Vec2& hi, const std::string& field,
                          const std::string& what) const {
    const double slack = limits_.containment_slack;
    if ((lo.array() < arena_min_.array() - slack).any() ||
        (hi.array() > arena_max_.array() + slack).any())
      fail(field, what + " spans [" + format_number(lo.x()) + ", " + format_number(hi.x()) +
                      "] x [" + format_number(lo.y()) + ", " + format_number(hi.y()) +
                      "], outside the arena [" + format_number(arena_min_.x()) + ", " +
                      format_number(arena_max_.x()) + "] x [" + format_number(arena_min_.y()) +
                      ", " + format_number(arena_max_.y()) + "]");
  }

  /// The size caps first: every later check is at least linear in them.
  void check_counts(const Scene& scene) const {
    const auto cap = [this](const char* field, std::size_t n, std::size_t max, const char* what,
                            const char* limit) {
      if (n > max)
        fail(field, std::to_string(n) + " " + what + ", more than the " + std::to_string(max) +
                        " a scene may have (SceneLimits::" + limit + ")");
    };
    cap("walls", scene.walls.size(), limits_.max_walls, "walls", "max_walls");
    cap("bodies", scene.bodies.size(), limits_.max_bodies, "bodies", "max_bodies");
    std::size_t parts = 0;
    for (const Body& body : scene.bodies) parts += body.parts.size();
    cap("bodies", parts, limits_.max_parts, "body parts", "max_parts");
    cap("goal_objects", 1 + scene.more_goals.size(), limits_.max_bodies, "goal objects",
        "max_bodies");
  }


  void check_metadata(const Scene& scene) const {
    if (scene.task.empty()) fail("task", "empty task name");
    check_text(scene.task, "task");
    check_text(scene.paper_name, "paper_name");
    check_text(scene.source, "source");
    if (scene.category != "no-obstacle" && scene.category != "with-obstacle")
      fail("category", "must be \"no-obstacle\" or \"with-obstacle\", got " +
                           quote(scene.category));
  }

  void check_arena(const Scene& scene) {
    check_point(scene.arena_min, "arena.min", "arena minimum");
    check_point(scene.arena_max, "arena.max", "arena maximum");
    if ((scene.arena_min.array() >= scene.arena_max.array()).any())
      fail("arena", "minimum must be below maximum on both axes");
    arena_min_ = scene.arena_min;
    arena_max_ = scene.arena_max;
  }

  void check_wall(const NamedBox& wall, std::size_t i) const {
    const std::string path = "walls[" + std::to_string(i) + "]";
    check_name(wall.name, path + ".name");
    check_world_box(wall.box, path, "wall " + quote(wall.name));
  }

  void check_agent(const Agent& agent) const {
    check_name(agent.name, "agent.name");
    const std::string what = "agent " + quote(agent.name);
    check_point(agent.position, "agent.position", what + " position");
    check_number(agent.radius, "agent.radius", what + " radius");
    if (agent.radius <= 0.0)
      fail("agent.radius", what + " radius must be positive, got " + format_number(agent.radius));
    const Vec2 r = Vec2::Constant(agent.radius);
    check_inside_arena(agent.position - r, agent.position + r, "agent.position", what + " disc");
  }

  void check_body(const Body& body, std::size_t i) const {
    const std::string path = "bodies[" + std::to_string(i) + "]";
    check_name(body.name, path + ".name");
    const std::string what = "body " + quote(body.name);
    check_point(body.position, path + ".position", what + " position");
    if (body.parts.empty()) fail(path + ".parts", what + " has no parts");
    for (std::size_t k = 0; k < body.parts.size(); ++k) {
      const NamedBox& part = body.parts[k];
      const std::string part_path = path + ".parts[" + std::to_string(k) + "]";
      const std::string part_what = "part " + quote(part.name) + " of " + what;
      check_name(part.name, part_path + ".name");
      check_point(part.box.center, part_path + ".center", part_what + " center offset");
      // The world footprint at the initial position, which is what must lie in the arena.
      check_world_box(part_at(part, body.position), part_path, part_what);
    }
  }

  void check_goal(const Goal& goal, const std::string& field) const {
    check_name(goal.name, field + ".name");
    const std::string what = "goal " + quote(goal.name);
    check_point(goal.center, field + ".center", what + " center");
    check_extent(goal.size, field + ".size", what + " size");
    check_angle(goal.angle, field + ".angle", what);
    const Bounds bounds = shape_bounds(goal_region(goal));
    check_inside_arena(bounds.lower, bounds.upper, field, what);
  }

  /// One namespace for walls, bodies, parts, agent and goal: planners, plans and the validator
  /// refer to everything by name.
  void check_names(const Scene& scene) const {
    std::map<std::string, std::string> owner;  // name -> JSON path of its first use
    auto claim = [&](const std::string& name, const std::string& path) {
      const auto [it, inserted] = owner.emplace(name, path);
      if (!inserted)
        fail(path, "duplicate name " + quote(name) + " (already used by " + it->second + ")");
    };
    for (std::size_t i = 0; i < scene.walls.size(); ++i)
      claim(scene.walls[i].name, "walls[" + std::to_string(i) + "].name");
    for (std::size_t i = 0; i < scene.bodies.size(); ++i) {
      const Body& body = scene.bodies[i];
      const std::string path = "bodies[" + std::to_string(i) + "]";
      claim(body.name, path + ".name");
      for (std::size_t k = 0; k < body.parts.size(); ++k)
        if (body.parts[k].name != body.name)
          claim(body.parts[k].name, path + ".parts[" + std::to_string(k) + "].name");
    }
    claim(scene.agent.name, "agent.name");
    const std::vector<ObjectGoal> goals = scene.object_goals();
    for (std::size_t k = 0; k < goals.size(); ++k)
      claim(goals[k].goal.name, goal_path(scene, k) + ".name");
  }

  void check_references(const Scene& scene) const {
    const std::vector<ObjectGoal> goals = scene.object_goals();
    for (std::size_t k = 0; k < goals.size(); ++k) {
      const std::string field = goal_object_path(scene, k);
      if (scene.body_index(goals[k].object) < 0) fail(field, "unknown body " + quote(goals[k].object));
      for (std::size_t m = 0; m < k; ++m) {
        if (goals[m].object == goals[k].object)
          fail(field, "goal object " + quote(goals[k].object) + " listed twice");
        // Two objects cannot both end on one goal: their regions must be apart.
        const Goal& a = goals[m].goal;
        const Goal& b = goals[k].goal;
        if (regions_overlap(goal_region(a), goal_region(b)))
          fail(goal_path(scene, k), "goal " + quote(b.name) + " overlaps the goal " +
                                         quote(a.name) + " of " + quote(goals[m].object));
      }
    }
    const auto goal_of = [&](const std::string& name) {
      return std::find_if(goals.begin(), goals.end(),
                          [&](const ObjectGoal& g) { return g.object == name; });
    };
    for (std::size_t i = 0; i < scene.movable_obstacles.size(); ++i) {
      const std::string& name = scene.movable_obstacles[i];
      const std::string field = "movable_obstacles[" + std::to_string(i) + "]";
      if (scene.body_index(name) < 0) fail(field, "unknown body " + quote(name));
      if (const auto g = goal_of(name); g != goals.end())
        fail(field, quote(name) + " is the goal object of " + quote(g->goal.name) +
                        ", not an obstacle");
      const auto& listed = scene.movable_obstacles;
      if (std::find(listed.begin(), listed.end(), name) !=
          listed.begin() + static_cast<std::ptrdiff_t>(i))
        fail(field, "obstacle " + quote(name) + " listed twice");
    }
  }

  const std::string& file_;
  const SceneLimits& limits_;
  Vec2 arena_min_ = Vec2::Zero();
  Vec2 arena_max_ = Vec2::Zero();
};

}  // namespace

void validate_scene(const Scene& scene, const std::string& file, const SceneLimits& limits) {
  SceneValidator(file, limits).run(scene);
}

}  // namespace segman
