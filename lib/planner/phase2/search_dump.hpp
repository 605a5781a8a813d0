// The record of Phase II's forward search (paper IV-B, Fig. 2, 4, 5), for `--dump-search FILE`:
// plain data that the search fills as it runs, and its JSON form, from which the plotting tool
// draws the forest, the clustered removal paths and the LOGs of the expanded nodes.
//
// JSON layout (units: metres, m^2; ids index the arrays they name):
//   { "format": "segman-search-trace", "format_version": 1, "task": ..., "seed": ...,
//     "rounds": [ {                                    // one per Phase II call of the run
//        "round", "blockage_type" (0|1), "blocked", "agent_start", "outcome", "reason",
//        "expansions", "seconds", "solution_node" (-1: none), "selections": [node ids],
//        "effort": {"eliminations", "elimination_s", "pick_plans", "pick_plan_s", "relocations",
//                   "relocation_s", "termination_checks", "termination_s", "log_s"},
//        "eliminations": [{"subset": [names], "survived", "path_points"}],
//        "trees": [{"id", "subset", "batch", "cluster", "removal_path", "segment",
//                   "initial_positions"}],
//        "clusterings": [{"batch", "trees", "dtw", "normalised", "clusters", "cluster_sizes"}],
//        "nodes": [{"id", "parent", "tree", "subset", "depth", "visits", "status", "pnp_count",
//                   "moved_object", "moved_to", "agent", "positions",
//                   "configuration_score", "reachable_objects", "reachable_other_objects",
//                   "subset_weight", "score",
//                   "logs": [{"object", "window": {"min", "max"}, "red", "green", "blue",
//                             "score"}],
//                   "relocations": [{"expansion", "object", "reachable", "window", "red",
//                                    "green", "blue", "score", "polygons": {"red", "green",
//                                    "blue"}, "candidates": [{"subgoal", "feasible",
//                                    "placed", "score", "child", "reason"}]}]}]
//     } ] }
// A polygon set is a list of {"outer": [[x, y], ...], "holes": [[[x, y], ...], ...]}; the
// "polygons" of a relocation are present only when pictures were recorded.
#pragma once

#include "planner/phase2/local_occupancy_grid.hpp"
#include "planner/phase2/log_shapes.hpp"
#include "scene/scene.hpp"

#include <nlohmann/json.hpp>

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace segman {

/// Areas of one LOG (paper IV-B.3) and its configuration score.
struct LogAreasRecord {
  std::string object;
  LogWindow window;
  double red = 0.0, green = 0.0, blue = 0.0;
  double score = 0.0;  ///< S_x of this window
};

/// The red / green / blue regions of one LOG as polygons.
struct LogPolygons {
  std::vector<PolygonWithHoles2> red, green, blue;
};

/// One subgoal candidate tried for a relocation (paper IV-B.5).
struct CandidateRecord {
  Vec2 subgoal = Vec2::Zero();
  bool feasible = false;          ///< the optimizer and the validator accepted the pick-and-place
  Vec2 placed = Vec2::Zero();     ///< where the object ended (soft positionDiff), feasible only
  double score = 0.0;             ///< the child's node score, feasible only
  int child = -1;                 ///< id of the node it became, -1 when not kept
  std::string reason;             ///< why it was not feasible
};

/// One object of an expanded node's subset: reachable or not, and if so the LOG around its
/// current position that proposed the candidates.
struct RelocationRecord {
  int expansion = 0;  ///< the search iteration (0-based) that expanded the node
  std::string object;
  bool reachable = false;
  std::optional<LogAreasRecord> log;        ///< reachable only
  std::optional<LogPolygons> polygons;      ///< reachable and pictures recorded only
  std::vector<CandidateRecord> candidates;
};

struct NodeRecord {
  int id = 0;
  int parent = -1;  ///< -1 for a tree's root
  int tree = 0;
  std::vector<std::string> subset;
  int depth = 0;
  int visits = 1;
  std::string status;  ///< "open", "expanded", "dropped" (nothing reachable) or "solution"
  int pnp_count = 0;   ///< pick-and-places of the node's plan (the run's so far included)
  std::string moved_object;  ///< the object whose relocation created the node ("" for a root)
  Vec2 moved_to = Vec2::Zero();
  Vec2 agent = Vec2::Zero();
  std::vector<Vec2> positions;  ///< of the subset's objects, in subset order
  double configuration_score = 0.0;  ///< S_x
  int reachable_objects = -1;        ///< r of S_r = r + 1 (-1: no reachability computed yet)
  int reachable_other_objects = 0;   ///< *ref* multiplier - 1
  double subset_weight = 0.0;        ///< S_o (discounted) at the last scoring
  double score = 0.0;                ///< node score at the last selection round
  std::vector<LogAreasRecord> logs;  ///< scoring windows around the objects' initial positions
  std::vector<RelocationRecord> relocations;
};

struct TreeRecord {
  int id = 0;
  std::vector<std::string> subset;
  int batch = 0;
  int cluster = 0;  ///< index into the last clustering's clusters
  std::vector<Vec2> removal_path;       ///< the path found with the subset removed
  std::vector<Vec2> segment;            ///< its part inside the segment region (DTW input)
  std::vector<Vec2> initial_positions;  ///< of the subset's objects
};

/// The clustering (paper IV-B.2) after a batch: over every tree so far.
struct ClusteringRecord {
  int batch = 0;
  std::vector<int> trees;  ///< tree ids, the rows/columns of the matrices
  std::vector<std::vector<double>> dtw, normalised;
  std::vector<std::vector<int>> clusters;  ///< tree ids per cluster
  std::vector<int> cluster_sizes;          ///< |C_i| = sum of |o_set| over the members
};

struct EliminationRecord {
  std::vector<std::string> subset;
  bool survived = false;
  int path_points = 0;
};

/// Where a round's time went: calls and wall seconds of its expensive steps.
struct SearchEffort {
  int eliminations = 0;        ///< preliminary-elimination Bi-RRT queries
  double elimination_s = 0.0;
  int pick_plans = 0;          ///< reachability pick plans (S_r, expansion transits)
  double pick_plan_s = 0.0;
  int relocations = 0;         ///< relocation pick-and-place problems solved
  double relocation_s = 0.0;
  int termination_checks = 0;  ///< blocked-path checks of nodes (selected or new)
  double termination_s = 0.0;
  double log_s = 0.0;          ///< local occupancy grids and candidate sampling
};

struct SearchRoundRecord {
  int round = 0;
  int blockage_type = 0;
  std::string blocked;
  Vec2 agent_start = Vec2::Zero();
  std::string outcome;  ///< "cleared", "failed" or "timeout"
  std::string reason;
  int expansions = 0;
  double seconds = 0.0;
  int solution_node = -1;
  std::vector<int> selections;  ///< the node selected at each iteration
  SearchEffort effort;
  std::vector<EliminationRecord> eliminations;
  std::vector<TreeRecord> trees;
  std::vector<ClusteringRecord> clusterings;
  std::vector<NodeRecord> nodes;
};

/// Every Phase II round of one planning call.
struct SearchTrace {
  std::string task;
  std::uint64_t seed = 0;
  std::vector<SearchRoundRecord> rounds;
};

/// The LOG's areas and score, for a record.
LogAreasRecord log_areas_record(const std::string& object, const LocalOccupancyGrid& log);
/// The LOG's three regions as polygons (computed here; costs a few CGAL traversals).
LogPolygons log_polygons(const LocalOccupancyGrid& log);

nlohmann::json to_json(const SearchTrace& trace);
/// Writes to_json(trace), indented. Throws InputError when the file cannot be written.
void save_search_trace(const SearchTrace& trace, const std::filesystem::path& file);

}  // namespace segman
