// Object set generation (paper IV-B.2): which obstacle subsets get a tree in
// the forest, and their subset scores S_o.
//
// Subsets come smallest first from ObjectSubsetGenerator, one at a time; each goes through
// preliminary elimination (the blocked path with the subset deleted, BlockedPathQuery) and the
// survivors are taken y (Phase2Parameters::subsets_per_batch) per batch. After every batch all
// survivors so far are clustered again (the segment region then covers every survivor's
// objects, as *ref* find_collision_pairs recomputes it) and their weights S_o recomputed; the
// re-selection discounts a subset has already received are applied again to its new weight, so
// a tree that kept failing stays behind the new ones (*ref* would reset them; the paper's intent,
// "balance the depth and breadth of the search", is served better by keeping them).
#pragma once

#include "planner/phase2/blocked_path.hpp"
#include "planner/phase2/object_set_clustering.hpp"
#include "planner/phase2/object_subsets.hpp"
#include "planner/phase2/subset_scores.hpp"
#include "planner/planner.hpp"

#include <Eigen/Core>

#include <optional>
#include <random>
#include <vector>

namespace segman {

/// A subset that survived preliminary elimination, with the path found with it deleted.
struct SurvivingSubset {
  ObjectSet subset;
  std::vector<Vec2> removal_path;
  int batch = 0;
};

/// What one batch did: the subsets it tried, in order, and whether each survived.
struct EliminationBatch {
  int batch = 0;
  std::vector<ObjectSet> tried;
  std::vector<bool> survived;
  std::vector<int> path_points;  ///< removal path length of the survivors (0 otherwise)
  int survivors = 0;
  bool stopped = false;  ///< the deadline expired during the batch
};

class ObjectSetSelection {
 public:
  /// `obstacles`: the movable obstacles O. `initial`: the configuration Phase II started from
  /// (its object positions define the segment region).
  ObjectSetSelection(const BlockedPathQuery& query, std::vector<int> obstacles,
                     Configuration initial, const Phase2Parameters& params);

  /// Preliminary elimination of the next subsets until y survive or every subset was tried,
  /// then the clustering of all survivors. The World must be in the initial configuration.
  EliminationBatch next_batch(std::mt19937_64& rng, const Deadline& deadline);
  /// Every subset was tried.
  bool exhausted() const { return generator_.exhausted(); }

  const std::vector<SurvivingSubset>& survivors() const { return survivors_; }
  /// The segments of the survivors' paths compared by DTW, the raw and normalised DTW matrices
  /// and the clusters of the last clustering (indices = survivor indices).
  const std::vector<std::vector<Vec2>>& segments() const { return segments_; }
  const Eigen::MatrixXd& distances() const { return distances_; }
  const Eigen::MatrixXd& normalised_distances() const { return normalised_; }
  const SubsetClusters& clusters() const { return clusters_; }
  /// S_o of survivor `index` (weights, cluster ratios, discounts).
  const SubsetScores& scores() const { return *scores_; }
  /// Applies the re-selection discount to survivor `index` (paper IV-B.4, *ref* select_node).
  void discount(int index) { scores_->discount(index); }

 private:
  void cluster(std::mt19937_64& rng);

  const BlockedPathQuery& query_;
  ObjectSubsetGenerator generator_;
  Configuration initial_;
  const Phase2Parameters& params_;
  int batches_ = 0;
  std::vector<SurvivingSubset> survivors_;
  std::vector<std::vector<Vec2>> segments_;
  Eigen::MatrixXd distances_, normalised_;
  SubsetClusters clusters_;
  std::optional<SubsetScores> scores_;
};

}  // namespace segman
