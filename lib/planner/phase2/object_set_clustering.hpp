// Clustering of the surviving obstacle subsets by the similarity of their paths (paper IV-B.2,
// Fig. 4; docs/design.md "Phase II").
//
// Each subset o_set that survived preliminary elimination comes with the path found with o_set
// removed. Supersets of the critical subset follow nearly the same path, but Bi-RRT adds noise,
// so only the segment of each path inside a region around the obstacles is compared: pairwise
// DTW, normalised, linked below a threshold; clusters are the connected components.
#pragma once

#include "planner/phase2/object_subsets.hpp"
#include "planner/phase2/phase2_parameters.hpp"
#include "scene/scene.hpp"

#include <Eigen/Core>

#include <random>
#include <vector>

namespace segman {

/// The region whose path points are compared: the axis-aligned bounding box of the squares of
/// half side h around obstacle centres, boundary included.
///
/// Which centres: the paper takes "the smallest region containing each o in O"; *ref*
/// (find_collision_pairs) takes the squares (centre +- 0.5 m) of every object of every surviving
/// subset of the batch and their common bounding box, so all segments are cut by the same box.
/// Pass those centres (the objects' positions in the configuration Phase II started from).
struct SegmentRegion {
  Vec2 min = Vec2::Zero();
  Vec2 max = Vec2::Zero();

  /// The bounding box of [c - h, c + h]^2 over `centres` (an empty box for no centres).
  static SegmentRegion around(const std::vector<Vec2>& centres, double half_size);
  bool contains(const Vec2& p) const;
};

/// The longest contiguous run of `path` points inside `region` (the first such run on ties,
/// as *ref*'s max(new_paths, key=len)); empty when no point is inside.
std::vector<Vec2> segment_inside(const std::vector<Vec2>& path, const SegmentRegion& region);

/// The symmetric matrix of dtw_distance between every pair of segments (zero diagonal).
Eigen::MatrixXd dtw_distance_matrix(const std::vector<std::vector<Vec2>>& segments);

/// The matrix mapped by `mode` (see DistanceNormalisation). Infinite entries (an empty segment)
/// take no part in the normalisation and stay infinite: such a subset is never linked.
Eigen::MatrixXd normalise_distances(Eigen::MatrixXd distances, DistanceNormalisation mode);

/// The clusters C = {C_1, ..., C_k} of a list of subsets.
struct SubsetClusters {
  std::vector<int> cluster_of;        ///< per subset: its cluster index
  std::vector<std::vector<int>> members;  ///< per cluster: subset indices, increasing
  /// Per cluster: |C_i| as the reference counts it, the sum of |o_set| over its members
  /// (*ref* weight_collision_pairs: sum(len(key) for key in cluster)).
  std::vector<int> sizes;
  int largest_size = 0;  ///< max_k |C_k|

  int cluster_count() const { return static_cast<int>(members.size()); }
  /// |C_i| / max_k |C_k| for the cluster of subset `subset` (the cluster term of eq. 2).
  double size_ratio(int subset) const;
};

/// Links subsets i != j with normalised distance < threshold and returns the connected
/// components (union-find). Clusters are numbered by their smallest member.
SubsetClusters link_subsets(const std::vector<ObjectSet>& subsets,
                            const Eigen::MatrixXd& normalised_distances, double threshold);

/// The ablation of the clustering (Phase2Parameters::subset_clustering = random): as many
/// clusters as `clusters` has, of the same member counts, their members drawn at random from
/// `subsets`; |C_i| recomputed. Clusters are numbered by their smallest member.
SubsetClusters shuffle_cluster_members(const SubsetClusters& clusters,
                                      const std::vector<ObjectSet>& subsets, std::mt19937_64& rng);

/// The whole of IV-B.2 after elimination: segments of `paths[i]` (the path found with
/// subsets[i] removed) inside `region`, their DTW matrix normalised and linked per `params`.
SubsetClusters cluster_object_sets(const std::vector<ObjectSet>& subsets,
                                   const std::vector<std::vector<Vec2>>& paths,
                                   const SegmentRegion& region, const Phase2Parameters& params);

}  // namespace segman
