// Reading a Phase II search trace (segman_bench --dump-search FILE, paper IV-B) for the LOG
// picture (Fig. 5) and the forest picture (Fig. 2).
//
// The file is what lib/planner/phase2/search_dump.cpp writes ("segman-search-trace",
// format_version 1; its header documents every field). The writer is the source of truth; this
// reader takes the fields below and ignores all others (clusterings, eliminations, effort, ...).
// Units are metres and m^2, world frame; ids index the arrays they name.
//
//   { "format": "segman-search-trace", "format_version": 1,        (both required)
//     "task": "two-blocks", "seed": 1,                             (optional)
//     "rounds": [ ROUND, ... ] }    one per Phase II call of the run -> SearchDump::searches
//   ROUND = { "round", "blocked", "blockage_type", "outcome", "reason", "expansions",
//             "solution_node" (-1: none),                        (all optional)
//             "trees": [TREE, ...], "nodes": [NODE, ...] }
//   TREE  = { "id", "subset": [names],                              -> DumpTree::object_set
//             "batch", "cluster", "initial_positions" }             (optional)
//   NODE  = { "id", "tree" (a tree's id), "parent" (a node's id, -1 for a tree's root),
//             "score", "status" ("open", "expanded", "dropped", "solution"),
//             "agent": [x, y], "positions": [[x, y], ...]  (of the tree's subset, in its order),
//             "moved_object" ("" for a root),
//             "depth", "visits", "pnp_count", "configuration_score", "reachable_objects",
//             "reachable_other_objects", "subset_weight",            (optional)
//             "logs": [{"object", "window": {"min", "max"}, "red", "green", "blue", "score"}],
//                   the scoring LOGs around the objects' initial positions: areas only
//             "relocations": [{"expansion", "object", "reachable", "window", "red", "green",
//                   "blue", "score", "polygons": {"red", "green", "blue"},
//                   "candidates": [{"subgoal", "feasible", "child", "placed", "score",
//                   "reason"}]}] }
//                   the LOG around each reachable object's current position when the node was
//                   expanded, the candidate subgoals it proposed and what became of them;
//                   "polygons" only when the run recorded pictures (--dump-search does)
//   POLYGONS = [{"outer": [[x, y], ...], "holes": [[[x, y], ...], ...]}, ...]
//
// Derived: DumpNode::expanded is status == "expanded", DumpNode::solution is id ==
// solution_node (or status == "solution" when the round has no solution_node); a node's
// relocation is moved_object from the parent's position of that object (a root: the tree's
// initial position) to the node's; its configuration is agent + {subset[i]: positions[i]}.
//
// Required: format, format_version, rounds; a round's trees and nodes; a tree's id and subset; a
// node's id, tree, parent, score, status, agent, positions and moved_object; a LOG's object,
// window and areas; a relocation's object and reachable; a candidate's subgoal and feasible. A
// missing required field, a present field of the wrong type, a node naming an unknown tree or
// parent, positions that do not match the subset and a moved object outside it are InputErrors
// naming the file and the JSON path ("rounds[0].nodes[3].score: missing").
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

/// A subgoal candidate a LOG proposed (paper IV-B.5) and what became of it.
struct DumpCandidate {
  Vec2 subgoal = Vec2::Zero();
  bool feasible = false;         ///< the pick-and-place was found and validated
  int child = -1;                ///< id of the node it became, -1 when not kept
  std::optional<Vec2> placed;    ///< feasible only: where the object ended
  std::optional<double> score;   ///< feasible only: the child's node score
  std::string reason;            ///< infeasible only: why
};

struct DumpLog {
  std::string object;
  /// "score": a node's scoring LOG around the object's initial position ("logs": areas only);
  /// "subgoals": an expansion's LOG around its current position ("relocations").
  std::string purpose;
  int expansion = -1;  ///< "subgoals" only: the search iteration that expanded the node
  Vec2 window_min = Vec2::Zero(), window_max = Vec2::Zero();
  double red_area = 0.0, green_area = 0.0, blue_area = 0.0;  ///< m^2
  double score = 0.0;  ///< S_x of this window
  /// The regions were recorded ("polygons"); without them there is nothing to draw.
  bool has_regions = false;
  std::vector<DumpRegion> red, green, blue;
  std::vector<DumpCandidate> candidates;
};

struct DumpRelocation {
  std::string object;
  Vec2 from = Vec2::Zero(), to = Vec2::Zero();
};

struct DumpConfiguration {
  Vec2 agent = Vec2::Zero();
  std::map<std::string, Vec2> bodies;  ///< the tree's subset only
};

struct DumpNode {
  int id = 0;
  int tree = 0;     ///< index into DumpSearch::trees
  int parent = -1;  ///< index into DumpSearch::nodes, -1 for a root
  double score = 0.0;  ///< the node score S(n) of eq. 2 at the last selection round
  std::string status;  ///< "open", "expanded", "dropped" or "solution"
  bool expanded = false;  ///< status == "expanded"
  bool solution = false;  ///< the round's solution_node
  std::optional<int> depth, visits, pnp_count;
  std::optional<double> configuration_score;  ///< S_x
  std::optional<int> reachable;  ///< reachable_objects r (absent or -1 in the file: not known)
  std::optional<int> reachable_other_objects;
  std::optional<double> subset_weight;  ///< S_o
  std::optional<DumpRelocation> relocation;  ///< the pick-and-place that made it (not a root)
  DumpConfiguration configuration;
  std::vector<DumpLog> scoring_logs;  ///< "logs": purpose "score"
  std::vector<DumpLog> logs;  ///< "relocations" of reachable objects: purpose "subgoals"
  std::vector<std::string> unreachable;  ///< "relocations" of objects the agent could not reach
};

struct DumpTree {
  int id = 0;
  std::vector<std::string> object_set;  ///< the tree's "subset"
  std::optional<int> batch, cluster;
  std::vector<Vec2> initial_positions;  ///< of object_set (empty if absent)
};

/// One Phase II round ("rounds" entry).
struct DumpSearch {
  std::optional<int> round;
  std::string blocked;  ///< the writer's description of the blockage, shown as is
  std::optional<int> blockage_type;
  std::string outcome, reason;
  std::optional<int> expansions;
  int solution_node = -1;  ///< index into nodes, -1: none
  std::vector<DumpTree> trees;
  std::vector<DumpNode> nodes;  ///< parent and tree fields already resolved to indices
  /// Where the round found the bodies it knows of: the trees' initial positions, after the
  /// positions the solutions of earlier rounds left (bodies no round moved are not listed).
  std::map<std::string, Vec2> start_bodies;
};

struct SearchDump {
  std::string task;
  std::optional<std::uint64_t> seed;
  std::vector<DumpSearch> searches;  ///< the file's "rounds"
};

SearchDump read_search_dump(const std::filesystem::path& path);

/// "{obj1, obj4}"
std::string object_set_label(const std::vector<std::string>& object_set);

}  // namespace segman::plot
