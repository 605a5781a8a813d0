// Node selection (paper IV-B.4, eq. 2; docs/design.md "Phase II"): the score that picks
// which node n = (x, o_set) of the whole forest is expanded next.
//
// Both scores are pure functions of a few per-node statistics, gathered in NodeStats by the
// search loop:
//   paper (eq. 2):  S(n) = alpha sqrt(1/V_n)
//                        + gamma^V_n (|C_i| / max_k |C_k|) ((1/|o_set|) S_r(n) S_x(n))^2,
//                   S_r(n) = r + 1, r = number of objects of o_set reachable in x;
//   *ref* (node_score, which produced Table I):
//                   S(n) = c0 sqrt(1/V_n) + (S_x(n) sqrt(w_o) m)^2,
//                   m = 1 + number of the other objects of o_set reachable once the node's
//                   relocation is done (1 for a root), w_o the discounted subset weight
//                   (subset_scores.hpp), which already holds 1/|o_set|^2 and the cluster term.
#pragma once

#include "planner/phase2/phase2_parameters.hpp"

#include <cstddef>
#include <optional>
#include <vector>

namespace segman {

struct NodeStats {
  int object_set_size = 1;           ///< |o_set| (>= 1)
  int visits = 1;                    ///< V_n (>= 1; *ref* nodes start with one visit)
  /// S_x(n): the configuration score of the node, i.e. the mean over o in o_set of the LOG
  /// score of the window around o's initial position (local_occupancy_grid.hpp).
  double configuration_score = 0.0;
  int reachable_objects = 0;         ///< r of the paper: objects of o_set reachable in x
  int reachable_other_objects = 0;   ///< *ref* multiplier - 1 (0 for a root node)
  double cluster_ratio = 1.0;        ///< |C_i| / max_k |C_k| of the subset's cluster
  double subset_weight = 1.0;        ///< w_o of the subset, discounted (SubsetScores::weight)
};

/// Paper eq. 2 with alpha = params.paper_alpha, gamma = params.paper_gamma.
double paper_node_score(const NodeStats& node, const Phase2Parameters& params);
/// The reference implementation's score with c0 = params.reference_exploration.
double reference_node_score(const NodeStats& node, const Phase2Parameters& params);
/// The score selected by params.node_score_variant.
double node_score(const NodeStats& node, const Phase2Parameters& params);

/// The index of the highest score (the first one on ties); nullopt for an empty forest. NaN
/// scores are never selected.
std::optional<std::size_t> select_best(const std::vector<double>& scores);
/// select_best over node_score of each node.
std::optional<std::size_t> select_best(const std::vector<NodeStats>& nodes,
                                       const Phase2Parameters& params);

}  // namespace segman
