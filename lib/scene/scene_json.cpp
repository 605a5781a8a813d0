#include "scene/scene_json.hpp"

#include "scene/input_error.hpp"
#include "scene/input_file.hpp"
#include "scene/scene_validation.hpp"

#include <cmath>
#include <set>
#include <sstream>

namespace segman {
namespace {

using nlohmann::json;
using nlohmann::ordered_json;

/// The value `units` must have: every length in the file is in metres.
constexpr const char* kUnits = "m";

/// The JSON path of `key` in the object at `path`; the key may be the user's (an unknown field).
std::string join(const std::string& path, const std::string& key) {
  return path.empty() ? printable(key) : path + "." + printable(key);
}

std::string indexed(const std::string& path, std::size_t i) {
  return path + "[" + std::to_string(i) + "]";
}

/// Reads the fields of one JSON object, naming each by its JSON path in errors, and rejects the
/// fields it was not asked for (a misspelt optional field must not be silently ignored).
class ObjectReader {
 public:
  ObjectReader(const json& j, std::string path, const std::string& file)
      : j_(j), path_(std::move(path)), file_(file) {
    if (!j_.is_object())
      throw InputError(file_, path_.empty() ? "(document)" : path_,
                       std::string("expected an object, got ") + j_.type_name());
  }

  const json& get(const std::string& key) {
    seen_.insert(key);
    const auto it = j_.find(key);
    if (it == j_.end()) throw InputError(file_, join(path_, key), "missing field");
    return *it;
  }

  std::string field(const std::string& key) const { return join(path_, key); }

  std::string string(const std::string& key) {
    const json& v = get(key);
    if (!v.is_string()) mistyped(key, "a string", v);
    return v.get<std::string>();
  }

  double number(const std::string& key) { return as_number(get(key), field(key)); }

  Vec2 vec2(const std::string& key) {
    const json& v = get(key);
    if (!v.is_array() || v.size() != 2) {
      const std::string got = v.is_array() ? "an array of " + std::to_string(v.size())
                                           : std::string(v.type_name());
      throw InputError(file_, field(key), "expected [x, y], got " + got);
    }
    return Vec2(as_number(v[0], indexed(field(key), 0)), as_number(v[1], indexed(field(key), 1)));
  }

  const json& array(const std::string& key) {
    const json& v = get(key);
    if (!v.is_array()) mistyped(key, "an array", v);
    return v;
  }

  /// Call after reading every known field.
  void finish() const {
    for (const auto& item : j_.items())
      if (!seen_.count(item.key())) throw InputError(file_, field(item.key()), "unknown field");
  }

  double as_number(const json& v, const std::string& where) const {
    if (!v.is_number())
      throw InputError(file_, where, std::string("expected a number, got ") + v.type_name());
    return v.get<double>();
  }

 private:
  [[noreturn]] void mistyped(const std::string& key, const char* expected, const json& v) const {
    throw InputError(file_, field(key),
                     std::string("expected ") + expected + ", got " + v.type_name());
  }

  const json& j_;
  std::string path_;
  const std::string& file_;
  std::set<std::string> seen_;
};

/// A wall or a body part. Formats 1 to 3 know only the rounded box; format 4 adds `angle` and
/// `shape` ("box", the default, "disc" or "polygon").
NamedBox read_box(const json& j, const std::string& path, const std::string& file,
                  const char* center_key, int version) {
  ObjectReader r(j, path, file);
  NamedBox box;
  box.name = r.string("name");
  box.box.center = r.vec2(center_key);
  std::string shape = "box";
  if (version >= 4) {
    if (j.contains("angle")) box.box.angle = r.number("angle");
    if (j.contains("shape")) shape = r.string("shape");
  }
  if (shape == "box") {
    box.box.size = r.vec2("size");
    box.box.corner_radius = r.number("corner_radius");
  } else if (shape == "disc") {
    box.box = make_disc(box.box.center, r.number("radius"));
    if (j.contains("angle")) box.box.angle = r.number("angle");
  } else if (shape == "polygon") {
    box.box.kind = ShapeKind::Polygon;
    const json& vertices = r.array("vertices");
    // The cap before any work per vertex (the rules of scene_validation.hpp check it too).
    const std::size_t cap = SceneLimits{}.max_polygon_vertices;
    if (vertices.size() > cap)
      throw InputError(file, r.field("vertices"),
                       std::to_string(vertices.size()) + " vertices, more than the " + std::to_string(cap) +
                           " a polygon may have (SceneLimits::max_polygon_vertices)");
    for (std::size_t k = 0; k < vertices.size(); ++k) {
      const std::string where = indexed(r.field("vertices"), k);
      const json& v = vertices[k];
      if (!v.is_array() || v.size() != 2) throw InputError(file, where, "expected [x, y]");
      box.box.vertices.emplace_back(r.as_number(v[0], indexed(where, 0)), r.as_number(v[1], indexed(where, 1)));
    }
    if (j.contains("skin_radius")) box.box.corner_radius = r.number("skin_radius");
  } else {
    throw InputError(file, r.field("shape"), "must be \"box\", \"disc\" or \"polygon\", got " + quote(shape));
  }
  r.finish();
  return box;
}

std::vector<std::string> read_names(const json& array, const std::string& path,
                                    const std::string& file) {
  std::vector<std::string> names;
  for (std::size_t i = 0; i < array.size(); ++i) {
    if (!array[i].is_string())
      throw InputError(file, indexed(path, i),
                       std::string("expected a string, got ") + array[i].type_name());
    names.push_back(array[i].get<std::string>());
  }
  return names;
}

/// The file's format version: 1 .. Scene::kFormatVersion.
int check_format_version(ObjectReader& root, const std::string& file) {
  const json& v = root.get("format_version");
  if (!v.is_number_integer())
    throw InputError(file, "format_version",
                     std::string("expected an integer, got ") + v.type_name());
  const auto version = v.get<long long>();
  if (version < 1 || version > Scene::kFormatVersion)
    throw InputError(file, "format_version",
                     "unsupported version " + std::to_string(version) + " (this build reads 1 to " +
                         std::to_string(Scene::kFormatVersion) + ")");
  return static_cast<int>(version);
}

/// An object of numbers, e.g. {"wall_density": 0.25, "movables": 3}.
std::map<std::string, double> read_number_map(const json& j, const std::string& path,
                                              const std::string& file, const ObjectReader& reader) {
  if (!j.is_object())
    throw InputError(file, path, std::string("expected an object, got ") + j.type_name());
  std::map<std::string, double> numbers;
  for (const auto& item : j.items()) {
    const std::string where = join(path, item.key());
    if (item.key().empty()) throw InputError(file, where, "empty name");
    numbers[item.key()] = reader.as_number(item.value(), where);
  }
  return numbers;
}

GeneratorRecord read_generator(const json& j, const std::string& file) {
  ObjectReader r(j, "generator", file);
  GeneratorRecord g;
  g.program = r.string("program");
  const auto integer = [&](const char* key, long long max) {
    const json& v = r.get(key);
    if (!v.is_number_integer() || v.get<long long>() < 0 || v.get<long long>() > max)
      throw InputError(file, r.field(key), "expected an integer from 0 to " + std::to_string(max));
    return v.get<long long>();
  };
  g.version = static_cast<int>(integer("version", 1'000'000));
  g.family = r.string("family");
  g.seed = static_cast<std::uint64_t>(integer("seed", (1LL << 53)));
  g.index = static_cast<int>(integer("index", 1'000'000));
  g.parameters = read_number_map(r.get("parameters"), r.field("parameters"), file, r);
  g.certificate = read_number_map(r.get("certificate"), r.field("certificate"), file, r);
  r.finish();
  if (g.program.empty()) throw InputError(file, "generator.program", "empty");
  if (g.family.empty()) throw InputError(file, "generator.family", "empty");
  return g;
}

ordered_json vec2_json(const Vec2& v) { return ordered_json::array({v.x(), v.y()}); }

/// Format 4's fields (`shape`, `angle`) only where they differ from the default, so that a
/// scene of rounded boxes at angle 0 is written as it always was.
ordered_json box_json(const NamedBox& b, const char* center_key) {
  ordered_json j;
  j["name"] = b.name;
  const RoundedBox& shape = b.box;
  if (shape.kind == ShapeKind::Disc) j["shape"] = "disc";
  if (shape.kind == ShapeKind::Polygon) j["shape"] = "polygon";
  j[center_key] = vec2_json(shape.center);
  if (shape.angle != 0.0) j["angle"] = shape.angle;
  switch (shape.kind) {
    case ShapeKind::Box:
      j["size"] = vec2_json(shape.size);
      j["corner_radius"] = shape.corner_radius;
      break;
    case ShapeKind::Disc:
      j["radius"] = shape.corner_radius;
      break;
    case ShapeKind::Polygon:
      j["vertices"] = ordered_json::array();
      for (const Vec2& v : shape.vertices) j["vertices"].push_back(vec2_json(v));
      if (shape.corner_radius != 0.0) j["skin_radius"] = shape.corner_radius;
      break;
  }
  return j;
}

/// Whether the scene needs format 4: a shape that is not a rounded box at angle 0, or a turned
/// goal region.
bool needs_planar_format(const Scene& scene) {
  const auto plain = [](const RoundedBox& b) { return b.kind == ShapeKind::Box && b.angle == 0.0; };
  for (const NamedBox& w : scene.walls)
    if (!plain(w.box)) return true;
  for (const Body& body : scene.bodies)
    for (const NamedBox& p : body.parts)
      if (!plain(p.box)) return true;
  for (const ObjectGoal& g : scene.object_goals())
    if (g.goal.angle != 0.0) return true;
  return false;
}

ordered_json to_ordered_json(const Scene& scene) {
  ordered_json j;
  // The lowest version that holds the scene, so that readers of version 1 keep reading every
  // scene without a generator record.
  const int version = needs_planar_format(scene) ? 4 : !scene.more_goals.empty() ? 3 : scene.generator ? 2 : 1;
  j["format_version"] = version;
  j["units"] = kUnits;
  j["task"] = scene.task;
  j["paper_name"] = scene.paper_name;
  j["category"] = scene.category;
  j["source"] = scene.source;
  j["arena"] = {{"min", vec2_json(scene.arena_min)}, {"max", vec2_json(scene.arena_max)}};
  j["walls"] = ordered_json::array();
  for (const auto& w : scene.walls) j["walls"].push_back(box_json(w, "center"));
  j["agent"] = {{"name", scene.agent.name},
                {"position", vec2_json(scene.agent.position)},
                {"radius", scene.agent.radius}};
  j["bodies"] = ordered_json::array();
  for (const auto& body : scene.bodies) {
    ordered_json b;
    b["name"] = body.name;
    b["position"] = vec2_json(body.position);
    b["parts"] = ordered_json::array();
    for (const auto& part : body.parts) b["parts"].push_back(box_json(part, "center"));
    j["bodies"].push_back(std::move(b));
  }
  const auto goal_json = [](const Goal& goal) {
    ordered_json g{{"name", goal.name}, {"center", vec2_json(goal.center)}, {"size", vec2_json(goal.size)}};
    if (goal.angle != 0.0) g["angle"] = goal.angle;
    return g;
  };
  if (version < 3) {
    j["goal_object"] = scene.goal_object;
    j["movable_obstacles"] = scene.movable_obstacles;
    j["goal"] = goal_json(scene.goal);
  } else {
    j["goal_objects"] = ordered_json::array();
    for (const ObjectGoal& g : scene.object_goals())
      j["goal_objects"].push_back(ordered_json{{"object", g.object}, {"goal", goal_json(g.goal)}});
    j["movable_obstacles"] = scene.movable_obstacles;
  }
  if (const auto& g = scene.generator) {
    ordered_json record;
    record["program"] = g->program;
    record["version"] = g->version;
    record["family"] = g->family;
    record["seed"] = g->seed;
    record["index"] = g->index;
    // Counts are written as integers (3, not 3.0); they read back as the same double.
    const auto numbers = [](const std::map<std::string, double>& values) {
      ordered_json j = ordered_json::object();
      for (const auto& [name, v] : values) {
        if (std::abs(v) < 0x1.0p53 && v == std::trunc(v))
          j[name] = static_cast<long long>(v);
        else
          j[name] = v;
      }
      return j;
    };
    record["parameters"] = numbers(g->parameters);
    record["certificate"] = numbers(g->certificate);
    j["generator"] = std::move(record);
  }
  return j;
}

bool is_scalar_array(const ordered_json& j) {
  for (const auto& e : j)
    if (e.is_structured()) return false;
  return true;
}

/// Pretty printing with numeric arrays kept on one line ("center": [1.5, -0.5]); nlohmann's
/// dump() would spread every coordinate over its own line.
void write_pretty(std::ostream& os, const ordered_json& j, int indent) {
  const std::string pad(static_cast<std::size_t>(indent) + 2, ' ');
  const std::string close_pad(static_cast<std::size_t>(indent), ' ');
  if (j.is_object() && !j.empty()) {
    os << "{\n";
    std::size_t i = 0;
    for (const auto& item : j.items()) {
      os << pad << ordered_json(item.key()).dump() << ": ";
      write_pretty(os, item.value(), indent + 2);
      os << (++i < j.size() ? ",\n" : "\n");
    }
    os << close_pad << "}";
  } else if (j.is_array() && !j.empty() && !is_scalar_array(j)) {
    os << "[\n";
    for (std::size_t i = 0; i < j.size(); ++i) {
      os << pad;
      write_pretty(os, j[i], indent + 2);
      os << (i + 1 < j.size() ? ",\n" : "\n");
    }
    os << close_pad << "]";
  } else if (j.is_array()) {
    os << "[";
    for (std::size_t i = 0; i < j.size(); ++i) os << (i ? ", " : "") << j[i].dump();
    os << "]";
  } else {
    os << j.dump();
  }
}

}  // namespace

std::string goal_object_path(const Scene& scene, std::size_t k) {
  return scene.more_goals.empty() ? "goal_object" : indexed("goal_objects", k) + ".object";
}

std::string goal_path(const Scene& scene, std::size_t k) {
  return scene.more_goals.empty() ? "goal" : indexed("goal_objects", k) + ".goal";
}

Scene parse_scene(const json& j, const std::string& file) {
  ObjectReader root(j, "", file);
  const int version = check_format_version(root, file);
  if (root.string("units") != kUnits)
    throw InputError(file, "units", std::string("must be \"") + kUnits + "\" (metres)");

  Scene scene;
  scene.task = root.string("task");
  scene.paper_name = root.string("paper_name");
  scene.category = root.string("category");
  scene.source = root.string("source");

  ObjectReader arena(root.get("arena"), "arena", file);
  scene.arena_min = arena.vec2("min");
  scene.arena_max = arena.vec2("max");
  arena.finish();

  const json& walls = root.array("walls");
  for (std::size_t i = 0; i < walls.size(); ++i)
    scene.walls.push_back(read_box(walls[i], indexed("walls", i), file, "center", version));

  ObjectReader agent(root.get("agent"), "agent", file);
  scene.agent.name = agent.string("name");
  scene.agent.position = agent.vec2("position");
  scene.agent.radius = agent.number("radius");
  agent.finish();

  const json& bodies = root.array("bodies");
  for (std::size_t i = 0; i < bodies.size(); ++i) {
    const std::string path = indexed("bodies", i);
    ObjectReader b(bodies[i], path, file);
    Body body;
    body.name = b.string("name");
    body.position = b.vec2("position");
    const json& parts = b.array("parts");
    for (std::size_t k = 0; k < parts.size(); ++k)
      body.parts.push_back(read_box(parts[k], indexed(path + ".parts", k), file, "center", version));
    b.finish();
    scene.bodies.push_back(std::move(body));
  }

  const auto read_goal = [&](const json& g, const std::string& path) {
    ObjectReader goal(g, path, file);
    Goal out;
    out.name = goal.string("name");
    out.center = goal.vec2("center");
    out.size = goal.vec2("size");
    if (version >= 4 && g.contains("angle")) out.angle = goal.number("angle");
    goal.finish();
    return out;
  };
  if (version >= 3) {
    // Version 3: every goal object with its goal, in one list; the first is `goal_object`.
    const json& list = root.array("goal_objects");
    if (list.empty()) throw InputError(file, "goal_objects", "needs at least one goal object");
    for (std::size_t i = 0; i < list.size(); ++i) {
      const std::string path = indexed("goal_objects", i);
      ObjectReader entry(list[i], path, file);
      ObjectGoal g{entry.string("object"), read_goal(entry.get("goal"), path + ".goal")};
      entry.finish();
      if (i == 0) {
        scene.goal_object = g.object;
        scene.goal = g.goal;
      } else {
        scene.more_goals.push_back(std::move(g));
      }
    }
  } else {
    scene.goal_object = root.string("goal_object");
    scene.goal = read_goal(root.get("goal"), "goal");
  }
  scene.movable_obstacles = read_names(root.array("movable_obstacles"), "movable_obstacles", file);

  if (version >= 2 && j.contains("generator")) scene.generator = read_generator(root.get("generator"), file);
  root.finish();
  validate_scene(scene, file);
  return scene;
}

Scene load_scene(const std::filesystem::path& path) {
  return parse_scene(read_json_file(path), path.string());
}

json scene_to_json(const Scene& scene) { return json(to_ordered_json(scene)); }

std::string scene_to_text(const Scene& scene) {
  std::ostringstream os;
  write_pretty(os, to_ordered_json(scene), 0);
  os << "\n";
  return os.str();
}

void save_scene(const Scene& scene, const std::filesystem::path& path) {
  write_text_file(path, scene_to_text(scene));
}

}  // namespace segman
