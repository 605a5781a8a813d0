// Subset scores S_o (docs/design.md "Phase II", *ref* weight_collision_pairs and
// select_node): the prior of each obstacle subset's tree in the node score.
//
// The paper (IV-B.4) wants small subsets in large clusters first: "the score is inversely
// proportional to the size of the subset" and "the minimal subset is more likely to be in a
// larger cluster". The reference encodes both in one weight per subset,
//   w_o = (1 / |o_set|)^2 * sqrt(|C_i| / max_k |C_k|),   |C| = sum of |o_set| over the cluster,
// and multiplies it by 0.8 each time a node of that subset is selected again, so that a tree
// that keeps failing hands the search over to the next one.
#pragma once

#include "planner/phase2/object_set_clustering.hpp"
#include "planner/phase2/object_subsets.hpp"

#include <vector>

namespace segman {

class SubsetScores {
 public:
  /// Initial weights of `subsets` clustered as `clusters`; `reselection_discount` is
  /// Phase2Parameters::reselection_discount.
  SubsetScores(const std::vector<ObjectSet>& subsets, const SubsetClusters& clusters,
               double reselection_discount);

  int size() const { return static_cast<int>(weights_.size()); }
  /// The current (discounted) weight w_o of subset `subset`.
  double weight(int subset) const { return weights_.at(subset); }
  /// |C_i| / max_k |C_k| of the subset's cluster (eq. 2's cluster term).
  double cluster_ratio(int subset) const { return ratios_.at(subset); }
  /// How many times discount() was applied to `subset`.
  int selections(int subset) const { return selections_.at(subset); }
  /// Applies the re-selection discount once: w_o *= reselection_discount.
  void discount(int subset);

 private:
  std::vector<double> weights_;
  std::vector<double> ratios_;
  std::vector<int> selections_;
  double reselection_discount_;
};

}  // namespace segman
