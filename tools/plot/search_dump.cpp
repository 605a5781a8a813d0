#include "plot/search_dump.hpp"

#include "scene/input_error.hpp"
#include "scene/input_file.hpp"

#include <nlohmann/json.hpp>

namespace segman::plot {

namespace {

using nlohmann::json;

/// Typed access to a dump with errors naming the file and the JSON path.
class DumpReader {
 public:
  explicit DumpReader(std::string file) : file_(std::move(file)) {}

  [[noreturn]] void fail(const std::string& path, const std::string& problem) const {
    throw InputError(file_, path, problem);
  }
  const json& member(const json& object, const char* key, const std::string& path) const {
    if (!object.is_object() || !object.contains(key)) fail(path + "." + key, "missing");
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
    for (std::size_t i = 0; i < array(j, path).size(); ++i)
      out.push_back(point(j[i], path + "[" + std::to_string(i) + "]"));
    return out;
  }
  DumpRegion region(const json& j, const std::string& path) const {
    DumpRegion region;
    if (j.is_array()) {
      region.outer = points(j, path);
      return region;
    }
    region.outer = points(member(j, "outer", path), path + ".outer");
    if (const json* holes = optional(j, "holes"))
      for (std::size_t i = 0; i < array(*holes, path + ".holes").size(); ++i)
        region.holes.push_back(points((*holes)[i], path + ".holes[" + std::to_string(i) + "]"));
    return region;
  }
  std::vector<DumpRegion> regions(const json& object, const char* key,
                                  const std::string& path) const {
    std::vector<DumpRegion> out;
    if (const json* list = optional(object, key))
      for (std::size_t i = 0; i < array(*list, path + "." + key).size(); ++i)
        out.push_back(region((*list)[i], path + "." + key + "[" + std::to_string(i) + "]"));
    return out;
  }

  DumpLog log(const json& j, const std::string& path) const {
    DumpLog log;
    log.object = string(member(j, "object", path), path + ".object");
    if (const json* purpose = optional(j, "purpose")) log.purpose = string(*purpose, path + ".purpose");
    const json& window = member(j, "window", path);
    log.window_min = point(member(window, "min", path + ".window"), path + ".window.min");
    log.window_max = point(member(window, "max", path + ".window"), path + ".window.max");
    log.red = regions(j, "red", path);
    log.blue = regions(j, "blue", path);
    if (const json* areas = optional(j, "areas")) {
      const auto area = [&](const char* key) -> std::optional<double> {
        const json* a = optional(*areas, key);
        return a ? std::optional<double>(number(*a, path + ".areas." + key)) : std::nullopt;
      };
      log.red_area = area("red");
      log.green_area = area("green");
      log.blue_area = area("blue");
    }
    if (const json* candidates = optional(j, "candidates"))
      log.candidates = points(*candidates, path + ".candidates");
    return log;
  }

  DumpNode node(const json& j, const std::string& path, std::vector<int>& tree_ids,
                std::vector<int>& parent_ids) const {
    DumpNode node;
    node.id = integer(member(j, "id", path), path + ".id");
    tree_ids.push_back(integer(member(j, "tree", path), path + ".tree"));
    const json* parent = optional(j, "parent");
    parent_ids.push_back(parent ? integer(*parent, path + ".parent") : -1);
    node.score = number(member(j, "score", path), path + ".score");
    if (const json* v = optional(j, "visits")) node.visits = integer(*v, path + ".visits");
    if (const json* v = optional(j, "configuration_score"))
      node.configuration_score = number(*v, path + ".configuration_score");
    if (const json* v = optional(j, "reachable")) node.reachable = integer(*v, path + ".reachable");
    if (const json* v = optional(j, "expanded")) node.expanded = boolean(*v, path + ".expanded");
    if (const json* v = optional(j, "solution")) node.solution = boolean(*v, path + ".solution");
    if (const json* r = optional(j, "relocation")) {
      const std::string rp = path + ".relocation";
      node.relocation = DumpRelocation{string(member(*r, "object", rp), rp + ".object"),
                                       point(member(*r, "from", rp), rp + ".from"),
                                       point(member(*r, "to", rp), rp + ".to")};
    }
    if (const json* c = optional(j, "configuration")) {
      const std::string cp = path + ".configuration";
      DumpConfiguration configuration;
      if (const json* agent = optional(*c, "agent")) configuration.agent = point(*agent, cp + ".agent");
      if (const json* bodies = optional(*c, "bodies")) {
        if (!bodies->is_object()) fail(cp + ".bodies", "not an object {name: [x, y]}");
        for (const auto& [name, position] : bodies->items())
          configuration.bodies[name] = point(position, cp + ".bodies." + name);
      }
      node.configuration = std::move(configuration);
    }
    if (const json* logs = optional(j, "logs"))
      for (std::size_t i = 0; i < array(*logs, path + ".logs").size(); ++i)
        node.logs.push_back(log((*logs)[i], path + ".logs[" + std::to_string(i) + "]"));
    return node;
  }

  DumpSearch search(const json& j, const std::string& path) const {
    DumpSearch search;
    if (const json* blocked = optional(j, "blocked")) search.blocked = blocked->is_string()
                                                                          ? blocked->get<std::string>()
                                                                          : blocked->dump();
    std::vector<int> ids;
    if (const json* trees = optional(j, "trees"))
      for (std::size_t i = 0; i < array(*trees, path + ".trees").size(); ++i) {
        const json& t = (*trees)[i];
        const std::string tp = path + ".trees[" + std::to_string(i) + "]";
        DumpTree tree;
        const json* id = optional(t, "id");
        tree.id = id ? integer(*id, tp + ".id") : static_cast<int>(i);
        if (const json* set = optional(t, "object_set"))
          for (std::size_t k = 0; k < array(*set, tp + ".object_set").size(); ++k)
            tree.object_set.push_back(
                string((*set)[k], tp + ".object_set[" + std::to_string(k) + "]"));
        if (const json* c = optional(t, "cluster")) tree.cluster = integer(*c, tp + ".cluster");
        if (const json* s = optional(t, "subset_score"))
          tree.subset_score = number(*s, tp + ".subset_score");
        search.trees.push_back(std::move(tree));
      }
    const json& nodes = array(member(j, "nodes", path), path + ".nodes");
    std::vector<int> tree_ids, parent_ids;
    for (std::size_t i = 0; i < nodes.size(); ++i)
      search.nodes.push_back(node(nodes[i], path + ".nodes[" + std::to_string(i) + "]", tree_ids,
                                  parent_ids));
    // Resolve ids to indices. A tree only nodes mention is added with an empty object set.
    std::map<int, int> node_index;
    for (std::size_t i = 0; i < search.nodes.size(); ++i)
      if (!node_index.emplace(search.nodes[i].id, static_cast<int>(i)).second)
        fail(path + ".nodes[" + std::to_string(i) + "].id",
             "duplicate node id " + std::to_string(search.nodes[i].id));
    for (std::size_t i = 0; i < search.nodes.size(); ++i) {
      const std::string np = path + ".nodes[" + std::to_string(i) + "]";
      int tree = -1;
      for (std::size_t t = 0; t < search.trees.size(); ++t)
        if (search.trees[t].id == tree_ids[i]) tree = static_cast<int>(t);
      if (tree < 0) {
        if (optional(j, "trees"))
          fail(np + ".tree", "no tree has id " + std::to_string(tree_ids[i]));
        search.trees.push_back(DumpTree{tree_ids[i], {}, std::nullopt, std::nullopt});
        tree = static_cast<int>(search.trees.size()) - 1;
      }
      search.nodes[i].tree = tree;
      if (parent_ids[i] >= 0) {
        const auto parent = node_index.find(parent_ids[i]);
        if (parent == node_index.end() || parent->second == static_cast<int>(i))
          fail(np + ".parent", "no other node has id " + std::to_string(parent_ids[i]));
        search.nodes[i].parent = parent->second;
      }
    }
    // Parent links must end at a root: a walk longer than the node count is a cycle.
    for (std::size_t i = 0; i < search.nodes.size(); ++i) {
      int at = static_cast<int>(i);
      for (std::size_t steps = 0; at >= 0; ++steps) {
        if (steps > search.nodes.size())
          fail(path + ".nodes[" + std::to_string(i) + "].parent", "the parent links form a cycle");
        at = search.nodes[at].parent;
      }
    }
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
  SearchDump dump;
  if (const json* task = reader.optional(j, "task")) dump.task = reader.string(*task, "task");
  if (const json* seed = reader.optional(j, "seed")) {
    if (!seed->is_number_unsigned()) reader.fail("seed", "not a non-negative integer");
    dump.seed = seed->get<std::uint64_t>();
  }
  if (const json* searches = reader.optional(j, "searches")) {
    for (std::size_t i = 0; i < reader.array(*searches, "searches").size(); ++i)
      dump.searches.push_back(reader.search((*searches)[i], "searches[" + std::to_string(i) + "]"));
  } else {
    dump.searches.push_back(reader.search(j, "search"));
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
