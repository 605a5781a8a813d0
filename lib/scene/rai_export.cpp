#include "scene/rai_export.hpp"

#include "scene/input_error.hpp"
#include "scene/input_file.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <charconv>
#include <set>
#include <sstream>

namespace segman {
namespace {

/// The agent is an ssCylinder rounded by 2 cm, as in the published scenes. rai meshes cylinders with
/// 16 sides: its agent lies up to 3.5 mm inside the disc (a plain cylinder up to 3.8 mm), so a plan
/// made in rai can penetrate by that much in the scene's exact geometry (docs/external-planners.md).
/// A sphere would be exact, but the reference's optimizer then gets stuck on walls it passes with
/// its own agent model (its first pick failed on Wall and Wall Easy).
constexpr double kAgentRounding = 0.02;
/// Heights of the exported shapes (metres): rai is 3D, the scene is not; any value reads back.
/// Those of the published SeGMan's rai scenes: the floor's top at z = 0.1 and every shape 0.2 tall
/// standing on it, centred at z = 0.2, the height at which its code places the subgoals a carried
/// object must reach (a 3D position constraint: at another height no carry is feasible).
constexpr double kHeight = 0.2;
constexpr double kFloorThickness = 0.1;
constexpr double kFloorTop = 0.1;
constexpr double kCentre = kFloorTop + kHeight / 2;

/// The shortest text that reads back as the same double (std::to_chars).
std::string num(double x) {
  char text[32];
  const auto end = std::to_chars(text, text + sizeof text, x).ptr;
  return std::string(text, end);
}

class RaiWriter {
 public:
  RaiWriter(const Scene& scene, const std::string& file) : scene_(scene), file_(file) {}

  std::string text() {
    for (const NamedBox& w : scene_.walls) names_.insert(w.name);
    names_.insert(scene_.agent.name);
    for (const Body& b : scene_.bodies)
      for (const NamedBox& part : b.parts) names_.insert(part.name);
    for (const Body& b : scene_.bodies) names_.insert(b.name);
    for (const ObjectGoal& g : scene_.object_goals()) names_.insert(g.goal.name);
    os_ << "# " << scene_.task << " (" << scene_.paper_name << ", " << scene_.category
        << "), written by segman_bench export-rai\n";
    os_ << "world {}\n";
    const Vec2 c = 0.5 * (scene_.arena_min + scene_.arena_max), s = scene_.arena_max - scene_.arena_min;
    os_ << "floor (world) { shape:ssBox, Q:[" << num(c.x()) << " " << num(c.y()) << " " << num(kFloorTop - kFloorThickness / 2)
        << "], size:[" << num(s.x()) << " " << num(s.y()) << " " << num(kFloorThickness) << " 0], contact:1 }\n";
    for (std::size_t i = 0; i < scene_.walls.size(); ++i) {
      const NamedBox& w = scene_.walls[i];
      frame(w.name, "walls[" + std::to_string(i) + "].name", "world", w.box, kCentre, "");
    }
    const Agent& a = scene_.agent;
    joint_frame(name(a.name, "agent.name"), "agent.name");
    os_ << a.name << " (" << a.name << "Joint) { shape:ssCylinder, Q:[" << num(a.position.x()) << " "
        << num(a.position.y()) << " 0], size:[" << num(kHeight) << " " << num(a.radius) << " " << num(std::min(kAgentRounding, a.radius / 2))
        << "], joint:transXY, limits:[" << num(scene_.arena_min.x()) << " " << num(scene_.arena_max.x()) << " "
        << num(scene_.arena_min.y()) << " " << num(scene_.arena_max.y())
        << "], sampleUniform:1, contact:1, logical:{gripper} }\n";
    const std::vector<ObjectGoal> goals = scene_.object_goals();
    for (std::size_t b = 0; b < scene_.bodies.size(); ++b) body(b, goals);
    for (std::size_t k = 0; k < goals.size(); ++k) {
      const Goal& g = goals[k].goal;
      const std::string field = k == 0 ? "goal.name" : "goal_objects[" + std::to_string(k) + "].goal.name";
      os_ << name(g.name, field) << " (world) { shape:box, Q:" << pose(g.center, kFloorTop, g.angle) << ", size:["
          << num(g.size.x()) << " " << num(g.size.y()) << " 0.01], contact:0, logical:{goal} }\n";
    }
    if (goals.size() > 1) check_pairing(goals);
    return os_.str();
  }

 private:
  /// A rai frame name: the importer's parser ends a name at a blank or bracket.
  std::string name(const std::string& n, const std::string& field) const {
    for (const char ch : n)
      if (std::isspace(static_cast<unsigned char>(ch)) || std::string("(){}[],:\"'<>").find(ch) != std::string::npos)
        throw InputError(file_, field, "name " + quote(n) + " cannot be a rai frame name (blank, bracket or quote)");
    return n;
  }

  /// `<n>Joint`, the fixed frame under world that holds a jointed frame's height: rai keeps only
  /// the x, y of a transXY joint's own pose (its z would drop to 0, into the floor), and the rai
  /// scenes of the published SeGMan put the agent and every body under such a frame, which its
  /// code looks up by that name.
  void joint_frame(const std::string& n, const std::string& field) {
    const std::string joint = n + "Joint";
    if (names_.count(joint))
      throw InputError(file_, field, "rai names the joint frame of " + quote(n) + " " + quote(joint) +
                                         ", which is the name of another of the scene's frames");
    os_ << joint << " (world) { Q:[0 0 " << num(kCentre) << "] }\n";
  }

  static std::string pose(const Vec2& p, double z, double angle) {
    std::string q = "[" + num(p.x()) + " " + num(p.y()) + " " + num(z);
    if (angle != 0.0) q += " " + num(std::cos(angle / 2)) + " 0 0 " + num(std::sin(angle / 2));
    return q + "]";
  }

  void frame(const std::string& n, const std::string& field, const std::string& parent, const RoundedBox& s,
             double z, const std::string& extra) {
    os_ << name(n, field) << " (" << parent << ") { ";
    switch (s.kind) {
      case ShapeKind::Box:
        os_ << "shape:ssBox, Q:" << pose(s.center, z, s.angle) << ", size:[" << num(s.size.x()) << " "
            << num(s.size.y()) << " " << num(kHeight) << " " << num(s.corner_radius) << "]";
        break;
      case ShapeKind::Disc:
        os_ << "shape:cylinder, Q:" << pose(s.center, z, s.angle) << ", size:[" << num(kHeight) << " "
            << num(s.corner_radius) << "]";
        break;
      case ShapeKind::Polygon:
        os_ << "shape:ssCvx, Q:" << pose(s.center, z, s.angle) << ", core:[";
        for (std::size_t k = 0; k < s.vertices.size(); ++k)
          os_ << (k ? " " : "") << num(s.vertices[k].x()) << " " << num(s.vertices[k].y()) << " 0";
        os_ << "], size:[" << num(s.corner_radius) << "]";
        break;
    }
    os_ << ", contact:1" << extra << " }\n";
  }

  void body(std::size_t b, const std::vector<ObjectGoal>& goals) {
    const Body& body = scene_.bodies[b];
    const std::string path = "bodies[" + std::to_string(b) + "]";
    std::string marker;
    for (const ObjectGoal& g : goals)
      if (g.object == body.name) marker = ", logical:{movable_go}";
    for (const std::string& o : scene_.movable_obstacles)
      if (o == body.name) marker = ", logical:{movable_o}";
    const Vec2& p = body.position;
    std::size_t first_child = 0;
    joint_frame(name(body.name, path + ".name"), path + ".name");
    const std::string joint = body.name + "Joint";
    if (body.parts.front().name == body.name) {
      // The root carries the first part: its pose is the body's plus the part's offset, so the
      // part offset rides in a frame of its own when it is not zero.
      const RoundedBox& part = body.parts.front().box;
      if (part.center == Vec2::Zero()) {
        frame(body.name, path + ".name", joint, [&] { RoundedBox s = part; s.center = p; return s; }(), 0.0,
              ", joint:rigid" + marker);
        first_child = 1;
      }
    }
    if (first_child == 0)
      os_ << body.name << " (" << joint << ") { Q:[" << num(p.x()) << " " << num(p.y()) << " 0], joint:rigid"
          << marker << " }\n";
    for (std::size_t k = first_child; k < body.parts.size(); ++k) {
      const NamedBox& part = body.parts[k];
      if (part.name == body.name)
        throw InputError(file_, path + ".parts[" + std::to_string(k) + "].name",
                         "a part bearing the body's name must be its first, at offset [0, 0], to be written as rai");
      frame(part.name, path + ".parts[" + std::to_string(k) + "].name", body.name, part.box, 0.0, "");
    }
  }

  /// import_rai pairs several goal objects with their goals by trailing number (objK, goalK).
  void check_pairing(const std::vector<ObjectGoal>& goals) const {
    const auto number = [](const std::string& n) {
      std::size_t k = n.size();
      while (k > 0 && std::isdigit(static_cast<unsigned char>(n[k - 1]))) --k;
      return n.substr(k);
    };
    for (std::size_t k = 0; k < goals.size(); ++k) {
      const std::string a = number(goals[k].object);
      const std::string b = number(goals[k].goal.name);
      bool unique = !a.empty() && a == b;
      for (std::size_t m = 0; m < goals.size(); ++m)
        if (m != k && number(goals[m].goal.name) == a) unique = false;
      if (!unique)
        throw InputError(file_, "goal_objects[" + std::to_string(k) + "]",
                         "goal object " + quote(goals[k].object) + " and its goal " + quote(goals[k].goal.name) +
                             " do not end in the same number, which is how rai files pair them (objK, goalK)");
    }
  }

  const Scene& scene_;
  const std::string& file_;
  std::set<std::string> names_;  ///< every frame name of the scene
  std::ostringstream os_;
};

}  // namespace

std::string scene_to_rai(const Scene& scene, const std::string& file) { return RaiWriter(scene, file).text(); }

void export_rai(const Scene& scene, const std::filesystem::path& path, const std::string& scene_file) {
  write_text_file(path, scene_to_rai(scene, scene_file));
}

}  // namespace segman
