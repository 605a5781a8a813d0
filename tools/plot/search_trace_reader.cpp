#include "plot/search_trace_reader.hpp"

#include "scene/input_error.hpp"
#include "scene/input_file.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>

namespace segman::plot {

namespace {

using nlohmann::json;

constexpr const char* kFormat = "segman-search-trace";
constexpr int kFormatVersion = 1;

std::string at(const std::string& path, std::size_t i) {
  return path + "[" + std::to_string(i) + "]";
}

/// Typed access to a dump with errors naming the file and the JSON path.
class DumpReader {
 public:
  explicit DumpReader(std::string file) : file_(std::move(file)) {}

  [[noreturn]] void fail(const std::string& path, const std::string& problem) const {
    throw InputError(file_, path, problem);
  }
  static std::string child(const std::string& path, const char* key) {
    return path.empty() ? std::string(key) : path + "." + key;
  }
  const json& member(const json& object, const char* key, const std::string& path) const {
    if (!object.is_object()) fail(path, "not an object");
    if (!object.contains(key)) fail(child(path, key), "missing");
    return object[key];
  }
  /// The member, or nullptr when absent or null.
  const json* optional(const json& object, const char* key) const {
    if (!object.is_object() || !object.contains(key) || object[key].is_null()) return nullptr;
    return &object[key];
  }
  double number(const json& j, const std::string& path) const {
    if (!j.is_number()) fail(path, "not a number");
    return j.get<double>();
  }
  int integer(const json& j, const std::string& path) const {
    if (!j.is_number_integer()) fail(path, "not an integer");
    return j.get<int>();
  }
  std::string string(const json& j, const std::string& path) const {
    if (!j.is_string()) fail(path, "not a string");
    return j.get<std::string>();
  }
  bool boolean(const json& j, const std::string& path) const {
    if (!j.is_boolean()) fail(path, "not true or false");
    return j.get<bool>();
  }
  const json& array(const json& j, const std::string& path) const {
    if (!j.is_array()) fail(path, "not an array");
    return j;
  }
  Vec2 point(const json& j, const std::string& path) const {
    if (!j.is_array() || j.size() != 2) fail(path, "not a point [x, y]");
    return Vec2(number(j[0], path + "[0]"), number(j[1], path + "[1]"));
  }
  std::vector<Vec2> points(const json& j, const std::string& path) const {
    std::vector<Vec2> out;
    for (std::size_t i = 0; i < array(j, path).size(); ++i) out.push_back(point(j[i], at(path, i)));
    return out;
  }
  std::vector<std::string> strings(const json& j, const std::string& path) const {
    std::vector<std::string> out;
    for (std::size_t i = 0; i < array(j, path).size(); ++i)
      out.push_back(string(j[i], at(path, i)));
    return out;
  }

  // Required and optional members of a type.
  double number_of(const json& o, const char* key, const std::string& path) const {
    return number(member(o, key, path), child(path, key));
  }
  int integer_of(const json& o, const char* key, const std::string& path) const {
    return integer(member(o, key, path), child(path, key));
  }
  std::string string_of(const json& o, const char* key, const std::string& path) const {
    return string(member(o, key, path), child(path, key));
  }
  std::optional<int> optional_integer(const json& o, const char* key,
                                      const std::string& path) const {
    const json* v = optional(o, key);
    return v ? std::optional<int>(integer(*v, child(path, key))) : std::nullopt;
  }
  std::optional<double> optional_number(const json& o, const char* key,
                                        const std::string& path) const {
    const json* v = optional(o, key);
    return v ? std::optional<double>(number(*v, child(path, key))) : std::nullopt;
  }
  std::string optional_string(const json& o, const char* key, const std::string& path) const {
    const json* v = optional(o, key);
    return v ? string(*v, child(path, key)) : std::string();
  }

  /// POLYGONS = [{"outer": [[x, y], ...], "holes": [[[x, y], ...], ...]}, ...]
  std::vector<DumpRegion> regions(const json& j, const std::string& path) const {
    std::vector<DumpRegion> out;
    for (std::size_t i = 0; i < array(j, path).size(); ++i) {
      const std::string rp = at(path, i);
      DumpRegion region;
      region.outer = points(member(j[i], "outer", rp), rp + ".outer");
      if (const json* holes = optional(j[i], "holes"))
        for (std::size_t k = 0; k < array(*holes, rp + ".holes").size(); ++k)
          region.holes.push_back(points((*holes)[k], at(rp + ".holes", k)));
      out.push_back(std::move(region));
    }
    return out;
  }

  /// The window and the areas of a LOG ("logs" entries, reachable "relocations" entries).
  void log_areas(const json& j, const std::string& path, DumpLog& log) const {
    const json& window = member(j, "window", path);
    log.window_min = point(member(window, "min", path + ".window"), path + ".window.min");
    log.window_max = point(member(window, "max", path + ".window"), path + ".window.max");
    log.red_area = number_of(j, "red", path);
    log.green_area = number_of(j, "green", path);
    log.blue_area = number_of(j, "blue", path);
    if (const auto score = optional_number(j, "score", path)) log.score = *score;
  }

  DumpLog scoring_log(const json& j, const std::string& path) const {
    DumpLog log;
    log.object = string_of(j, "object", path);
    log.purpose = "score";
    log_areas(j, path, log);
    return log;
  }

  DumpCandidate candidate(const json& j, const std::string& path) const {
    DumpCandidate c;
    c.subgoal = point(member(j, "subgoal", path), path + ".subgoal");
    c.feasible = boolean(member(j, "feasible", path), path + ".feasible");
    if (const auto child = optional_integer(j, "child", path)) c.child = *child;
    if (const json* placed = optional(j, "placed")) c.placed = point(*placed, path + ".placed");
    c.score = optional_number(j, "score", path);
    c.reason = optional_string(j, "reason", path);
    return c;
  }

  /// A "relocations" entry: the LOG of a reachable object, or the object's name if unreachable.
  void relocation(const json& j, const std::string& path, DumpNode& node) const {
    const std::string object = string_of(j, "object", path);
    // The writer records a LOG (window and areas) for every reachable object, none otherwise.
    if (!boolean(member(j, "reachable", path), path + ".reachable") || !optional(j, "window")) {
      node.unreachable.push_back(object);
      return;
    }
    DumpLog log;
    log.object = object;
    log.purpose = "subgoals";
    if (const auto expansion = optional_integer(j, "expansion", path)) log.expansion = *expansion;
    log_areas(j, path, log);
    if (const json* polygons = optional(j, "polygons")) {
      const std::string pp = path + ".polygons";
      log.has_regions = true;
      log.red = regions(member(*polygons, "red", pp), pp + ".red");
      log.green = regions(member(*polygons, "green", pp), pp + ".green");
      log.blue = regions(member(*polygons, "blue", pp), pp + ".blue");
    }
    if (const json* candidates = optional(j, "candidates"))
      for (std::size_t i = 0; i < array(*candidates, path + ".candidates").size(); ++i)
        log.candidates.push_back(candidate((*candidates)[i], at(path + ".candidates", i)));
    node.logs.push_back(std::move(log));
  }

  /// Positions of a node: what it needs of the file before the trees and parents are resolved.
  struct RawNode {
    int tree_id = 0, parent_id = -1;
    std::string moved_object;
    std::vector<Vec2> positions;
  };

  DumpNode node(const json& j, const std::string& path, RawNode& raw) const {
    DumpNode node;
    node.id = integer_of(j, "id", path);
    raw.tree_id = integer_of(j, "tree", path);
    raw.parent_id = integer_of(j, "parent", path);
    node.score = number_of(j, "score", path);
    node.status = string_of(j, "status", path);
    node.expanded = node.status == "expanded";
    node.configuration.agent = point(member(j, "agent", path), path + ".agent");
    raw.positions = points(member(j, "positions", path), path + ".positions");
    raw.moved_object = string_of(j, "moved_object", path);
    node.depth = optional_integer(j, "depth", path);
    node.visits = optional_integer(j, "visits", path);
    node.pnp_count = optional_integer(j, "pnp_count", path);
    node.configuration_score = optional_number(j, "configuration_score", path);
    if (const auto r = optional_integer(j, "reachable_objects", path); r && *r >= 0)
      node.reachable = r;
    node.reachable_other_objects = optional_integer(j, "reachable_other_objects", path);
    node.subset_weight = optional_number(j, "subset_weight", path);
    if (const json* logs = optional(j, "logs"))
      for (std::size_t i = 0; i < array(*logs, path + ".logs").size(); ++i)
        node.scoring_logs.push_back(scoring_log((*logs)[i], at(path + ".logs", i)));
    if (const json* relocations = optional(j, "relocations"))
      for (std::size_t i = 0; i < array(*relocations, path + ".relocations").size(); ++i)
        relocation((*relocations)[i], at(path + ".relocations", i), node);
    return node;
  }

  DumpTree tree(const json& j, const std::string& path) const {
    DumpTree tree;
    tree.id = integer_of(j, "id", path);
    tree.object_set = strings(member(j, "subset", path), path + ".subset");
    tree.batch = optional_integer(j, "batch", path);
    tree.cluster = optional_integer(j, "cluster", path);
    if (const json* initial = optional(j, "initial_positions")) {
      tree.initial_positions = points(*initial, path + ".initial_positions");
      if (tree.initial_positions.size() != tree.object_set.size())
        fail(path + ".initial_positions",
             std::to_string(tree.initial_positions.size()) + " positions for the " +
                 std::to_string(tree.object_set.size()) + " objects of the subset " +
                 object_set_label(tree.object_set));
    }
    return tree;
  }

  DumpSearch search(const json& j, const std::string& path) const {
    DumpSearch search;
    search.round = optional_integer(j, "round", path);
    search.blocked = optional_string(j, "blocked", path);
    search.blockage_type = optional_integer(j, "blockage_type", path);
    search.outcome = optional_string(j, "outcome", path);
    search.reason = optional_string(j, "reason", path);
    search.expansions = optional_integer(j, "expansions", path);

    const json& trees = array(member(j, "trees", path), path + ".trees");
    std::map<int, int> tree_index;
    for (std::size_t i = 0; i < trees.size(); ++i) {
      search.trees.push_back(tree(trees[i], at(path + ".trees", i)));
      if (!tree_index.emplace(search.trees.back().id, static_cast<int>(i)).second)
        fail(at(path + ".trees", i) + ".id",
             "duplicate tree id " + std::to_string(search.trees.back().id));
    }

    const std::string nodes_path = path + ".nodes";
    const json& nodes = array(member(j, "nodes", path), nodes_path);
    std::vector<RawNode> raw(nodes.size());
    std::map<int, int> node_index;
    for (std::size_t i = 0; i < nodes.size(); ++i) {
      search.nodes.push_back(node(nodes[i], at(nodes_path, i), raw[i]));
      if (!node_index.emplace(search.nodes.back().id, static_cast<int>(i)).second)
        fail(at(nodes_path, i) + ".id",
             "duplicate node id " + std::to_string(search.nodes.back().id));
    }

    // Resolve ids to indices, then the positions of the subset.
    for (std::size_t i = 0; i < search.nodes.size(); ++i) {
      const std::string np = at(nodes_path, i);
      DumpNode& node = search.nodes[i];
      const auto t = tree_index.find(raw[i].tree_id);
      if (t == tree_index.end()) fail(np + ".tree", "no tree has id " + std::to_string(raw[i].tree_id));
      node.tree = t->second;
      if (raw[i].parent_id >= 0) {
        const auto parent = node_index.find(raw[i].parent_id);
        if (parent == node_index.end() || parent->second == static_cast<int>(i))
          fail(np + ".parent", "no other node has id " + std::to_string(raw[i].parent_id));
        node.parent = parent->second;
      }
      const std::vector<std::string>& subset = search.trees[node.tree].object_set;
      if (raw[i].positions.size() != subset.size())
        fail(np + ".positions", std::to_string(raw[i].positions.size()) + " positions for the " +
                                    std::to_string(subset.size()) + " objects of its tree's subset " +
                                    object_set_label(subset));
      for (std::size_t k = 0; k < subset.size(); ++k)
        node.configuration.bodies[subset[k]] = raw[i].positions[k];
    }
    // Parent links must end at a root: a walk longer than the node count is a cycle.
    for (std::size_t i = 0; i < search.nodes.size(); ++i) {
      int node = static_cast<int>(i);
      for (std::size_t steps = 0; node >= 0; ++steps) {
        if (steps > search.nodes.size())
          fail(at(nodes_path, i) + ".parent", "the parent links form a cycle");
        node = search.nodes[node].parent;
      }
    }
    // The relocation that made each node: from the parent's position of the moved object (a
    // root: the tree's initial one) to the node's.
    for (std::size_t i = 0; i < search.nodes.size(); ++i) {
      DumpNode& node = search.nodes[i];
      const std::string& moved = raw[i].moved_object;
      if (moved.empty()) continue;
      const DumpTree& tree = search.trees[node.tree];
      const auto k = std::find(tree.object_set.begin(), tree.object_set.end(), moved) -
                     tree.object_set.begin();
      if (k == static_cast<std::ptrdiff_t>(tree.object_set.size()))
        fail(at(nodes_path, i) + ".moved_object",
             quote(moved) + " is not in its tree's subset " + object_set_label(tree.object_set));
      Vec2 from = raw[i].positions[k];
      if (node.parent >= 0) {
        const auto& parent_set = search.trees[search.nodes[node.parent].tree].object_set;
        const auto pk = std::find(parent_set.begin(), parent_set.end(), moved) - parent_set.begin();
        if (pk == static_cast<std::ptrdiff_t>(parent_set.size()))
          fail(at(nodes_path, i) + ".moved_object",
               quote(moved) + " is not in its parent's subset " + object_set_label(parent_set));
        from = raw[node.parent].positions[pk];
      } else if (!tree.initial_positions.empty()) {
        from = tree.initial_positions[k];
      }
      node.relocation = DumpRelocation{moved, from, raw[i].positions[k]};
    }

    if (const auto solution = optional_integer(j, "solution_node", path); solution && *solution >= 0) {
      const auto s = node_index.find(*solution);
      if (s == node_index.end())
        fail(path + ".solution_node", "no node has id " + std::to_string(*solution));
      search.solution_node = s->second;
    } else if (!solution) {
      for (std::size_t i = 0; i < search.nodes.size(); ++i)
        if (search.nodes[i].status == "solution") search.solution_node = static_cast<int>(i);
    }
    if (search.solution_node >= 0) search.nodes[search.solution_node].solution = true;
    return search;
  }

 private:
  std::string file_;
};

}  // namespace

SearchDump read_search_dump(const std::filesystem::path& path) {
  const json j = read_json_file(path);
  const DumpReader reader(path.string());
  if (!j.is_object()) reader.fail("", "not a JSON object");
  const json* format = reader.optional(j, "format");
  if (!format)
    reader.fail("format", std::string("missing (expected \"") + kFormat +
                              "\", the search trace of segman_bench --dump-search)");
  if (reader.string(*format, "format") != kFormat)
    reader.fail("format", quote(format->get<std::string>()) + " is not \"" + kFormat + "\"");
  if (reader.integer(reader.member(j, "format_version", ""), "format_version") != kFormatVersion)
    reader.fail("format_version", "unsupported format_version " + j["format_version"].dump() +
                                      " (expected " + std::to_string(kFormatVersion) + ")");
  SearchDump dump;
  dump.task = reader.optional_string(j, "task", "");
  if (const json* seed = reader.optional(j, "seed")) {
    if (!seed->is_number_unsigned()) reader.fail("seed", "not a non-negative integer");
    dump.seed = seed->get<std::uint64_t>();
  }
  const json& rounds = reader.array(reader.member(j, "rounds", ""), "rounds");
  for (std::size_t i = 0; i < rounds.size(); ++i) {
    DumpSearch search = reader.search(rounds[i], at("rounds", i));
    // Where the bodies were when the round began: as the earlier rounds' solutions left them,
    // then as this round's trees found them.
    if (!dump.searches.empty()) {
      const DumpSearch& previous = dump.searches.back();
      search.start_bodies = previous.start_bodies;
      if (previous.solution_node >= 0)
        for (const auto& [name, position] :
             previous.nodes[previous.solution_node].configuration.bodies)
          search.start_bodies[name] = position;
    }
    for (const DumpTree& tree : search.trees)
      for (std::size_t k = 0; k < tree.initial_positions.size(); ++k)
        search.start_bodies[tree.object_set[k]] = tree.initial_positions[k];
    dump.searches.push_back(std::move(search));
  }
  return dump;
}

std::string object_set_label(const std::vector<std::string>& object_set) {
  std::string label = "{";
  for (std::size_t i = 0; i < object_set.size(); ++i)
    label += (i ? ", " : "") + object_set[i];
  return label + "}";
}

}  // namespace segman::plot
