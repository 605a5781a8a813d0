// Reading a Phase II search dump (segman_bench --dump-search FILE, paper IV-B) for the LOG
// picture (Fig. 5) and the forest picture (Fig. 2).
//
// The reader is deliberately loose: it needs only the fields below, ignores every other field,
// and everything marked (optional) may be missing. Units are metres, world frame.
//
//   {
//     "task": "four-blocks", "seed": 3,                              (optional)
//     "searches": [ SEARCH, ... ]      one per Phase II call of the run (Lock, Slot: several);
//   }                                  a file holding a single SEARCH object at the top is fine
//   SEARCH = {
//     "blocked": "type0",                                            (optional, shown as is)
//     "trees": [ {"id": 0, "object_set": ["obj1", "obj4"],           (id optional: the index)
//                 "cluster": 1, "subset_score": 0.25} ],             (both optional)
//     "nodes": [ NODE, ... ]
//   }
//   NODE = {
//     "id": 7, "tree": 0,               tree: a tree's id
//     "parent": 3,                      null, -1 or absent for a root
//     "score": 0.41,                    the node score S(n) of eq. 2
//     "visits": 2, "configuration_score": 0.93, "reachable": 1,     (optional: V_n, S_x, r)
//     "expanded": true, "solution": false,                           (optional)
//     "relocation": {"object": "obj1", "from": [x, y], "to": [x, y]},
//                                       (optional) the PnP that made this node from its parent
//     "configuration": {"agent": [x, y], "bodies": {"obj1": [x, y], ...}},   (optional)
//     "logs": [ LOG, ... ]              (optional) the LOGs computed at this node
//   }
//   LOG = {
//     "object": "obj4",
//     "purpose": "score",               (optional) "score" (around o's initial position) or
//                                       "subgoals" (around its current position)
//     "window": {"min": [x, y], "max": [x, y]},
//     "red": [REGION, ...], "blue": [REGION, ...],   green = window - red - blue (a "green"
//                                       array may be given; the picture paints the window green)
//     "areas": {"red": a, "green": a, "blue": a},    (optional) m^2, printed in the picture
//     "candidates": [[x, y], ...]       (optional) candidate subgoals
//   }
//   REGION = {"outer": [[x, y], ...], "holes": [[[x, y], ...], ...]}   or just [[x, y], ...]
//
// A present field of the wrong type, a node naming an unknown tree or parent, and a missing
// required field (nodes, id, tree, score; a LOG's object and window) are InputErrors naming the
// file and the JSON path.
#pragma once

#include "scene/scene.hpp"

#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace segman::plot {

/// Outer boundary and holes, each a closed polygon.
struct DumpRegion {
  std::vector<Vec2> outer;
  std::vector<std::vector<Vec2>> holes;
};

struct DumpLog {
  std::string object;
  std::string purpose;
  Vec2 window_min = Vec2::Zero(), window_max = Vec2::Zero();
  std::vector<DumpRegion> red, blue;
  std::optional<double> red_area, green_area, blue_area;
  std::vector<Vec2> candidates;
};

struct DumpRelocation {
  std::string object;
  Vec2 from = Vec2::Zero(), to = Vec2::Zero();
};

struct DumpConfiguration {
  std::optional<Vec2> agent;
  std::map<std::string, Vec2> bodies;
};

struct DumpNode {
  int id = 0;
  int tree = 0;  ///< index into SearchDump::Search::trees
  int parent = -1;  ///< index into nodes, -1 for a root
  double score = 0.0;
  std::optional<int> visits;
  std::optional<double> configuration_score;
  std::optional<int> reachable;
  bool expanded = false;
  bool solution = false;
  std::optional<DumpRelocation> relocation;
  std::optional<DumpConfiguration> configuration;
  std::vector<DumpLog> logs;
};

struct DumpTree {
  int id = 0;
  std::vector<std::string> object_set;
  std::optional<int> cluster;
  std::optional<double> subset_score;
};

struct DumpSearch {
  std::string blocked;
  std::vector<DumpTree> trees;
  std::vector<DumpNode> nodes;  ///< parent and tree fields already resolved to indices
};

struct SearchDump {
  std::string task;
  std::optional<std::uint64_t> seed;
  std::vector<DumpSearch> searches;
};

SearchDump read_search_dump(const std::filesystem::path& path);

/// "{obj1, obj4}"
std::string object_set_label(const std::vector<std::string>& object_set);

}  // namespace segman::plot
