#include "planner/phase2/object_set_clustering.hpp"

#include "planner/phase2/dtw.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>

namespace segman {

namespace {

/// Disjoint sets with path halving; the forest of a few dozen subsets.
class UnionFind {
 public:
  explicit UnionFind(int n) : parent_(n) { std::iota(parent_.begin(), parent_.end(), 0); }
  int find(int i) {
    while (parent_[i] != i) {
      parent_[i] = parent_[parent_[i]];  // path halving
      i = parent_[i];
    }
    return i;
  }
  void unite(int i, int j) {
    const int ri = find(i), rj = find(j);
    if (ri != rj) parent_[std::max(ri, rj)] = std::min(ri, rj);  // root = smallest index
  }

 private:
  std::vector<int> parent_;
};

}  // namespace

SegmentRegion SegmentRegion::around(const std::vector<Vec2>& centres, double half_size) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  SegmentRegion region{Vec2(kInf, kInf), Vec2(-kInf, -kInf)};
  const Vec2 h(half_size, half_size);
  for (const Vec2& c : centres) {
    region.min = region.min.cwiseMin(c - h);
    region.max = region.max.cwiseMax(c + h);
  }
  return region;
}

bool SegmentRegion::contains(const Vec2& p) const {
  return p.x() >= min.x() && p.x() <= max.x() && p.y() >= min.y() && p.y() <= max.y();
}

std::vector<Vec2> segment_inside(const std::vector<Vec2>& path, const SegmentRegion& region) {
  std::size_t best_begin = 0, best_length = 0;
  std::size_t run_begin = 0, run_length = 0;
  for (std::size_t i = 0; i < path.size(); ++i) {
    if (!region.contains(path[i])) {
      run_length = 0;
      continue;
    }
    if (run_length == 0) run_begin = i;
    ++run_length;
    if (run_length > best_length) {  // strictly longer: the first longest run wins ties
      best_begin = run_begin;
      best_length = run_length;
    }
  }
  return {path.begin() + best_begin, path.begin() + best_begin + best_length};
}

Eigen::MatrixXd dtw_distance_matrix(const std::vector<std::vector<Vec2>>& segments) {
  const int n = static_cast<int>(segments.size());
  Eigen::MatrixXd d = Eigen::MatrixXd::Zero(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j) d(i, j) = d(j, i) = dtw_distance(segments[i], segments[j]);
  return d;
}

Eigen::MatrixXd normalise_distances(Eigen::MatrixXd d, DistanceNormalisation mode) {
  double largest = 0.0;
  double smallest_nonzero = std::numeric_limits<double>::infinity();
  for (Eigen::Index i = 0; i < d.size(); ++i) {
    const double v = d.data()[i];
    if (!std::isfinite(v)) continue;
    largest = std::max(largest, v);
    if (v > 0.0) smallest_nonzero = std::min(smallest_nonzero, v);
  }
  auto map_finite = [&d](auto f) {
    for (Eigen::Index i = 0; i < d.size(); ++i)
      if (std::isfinite(d.data()[i])) d.data()[i] = f(d.data()[i]);
  };
  switch (mode) {
    case DistanceNormalisation::MaxEntry:
      if (largest > 0.0) map_finite([largest](double v) { return v / largest; });
      break;
    case DistanceNormalisation::MinMaxNonZero:
      // *ref*: `if max_val > min_val` -- otherwise the raw distances are kept.
      if (largest > smallest_nonzero) {
        const double range = largest - smallest_nonzero;
        map_finite([smallest_nonzero, range](double v) { return (v - smallest_nonzero) / range; });
      }
      break;
  }
  return d;
}

double SubsetClusters::size_ratio(int subset) const {
  if (largest_size <= 0) return 0.0;
  return static_cast<double>(sizes.at(cluster_of.at(subset))) / largest_size;
}

SubsetClusters link_subsets(const std::vector<ObjectSet>& subsets,
                            const Eigen::MatrixXd& normalised_distances, double threshold) {
  const int n = static_cast<int>(subsets.size());
  if (normalised_distances.rows() != n || normalised_distances.cols() != n)
    throw std::invalid_argument("link_subsets: distance matrix does not match the subsets");
  UnionFind components(n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      if (i != j && normalised_distances(i, j) < threshold) components.unite(i, j);

  SubsetClusters clusters;
  clusters.cluster_of.assign(n, -1);
  std::vector<int> cluster_of_root(n, -1);
  for (int i = 0; i < n; ++i) {  // increasing i: clusters numbered by their smallest member
    const int root = components.find(i);
    if (cluster_of_root[root] < 0) {
      cluster_of_root[root] = clusters.cluster_count();
      clusters.members.emplace_back();
      clusters.sizes.push_back(0);
    }
    const int c = cluster_of_root[root];
    clusters.cluster_of[i] = c;
    clusters.members[c].push_back(i);
    clusters.sizes[c] += static_cast<int>(subsets[i].size());
  }
  for (int size : clusters.sizes) clusters.largest_size = std::max(clusters.largest_size, size);
  return clusters;
}

SubsetClusters shuffle_cluster_members(const SubsetClusters& clusters,
                                      const std::vector<ObjectSet>& subsets, std::mt19937_64& rng) {
  const int n = static_cast<int>(subsets.size());
  if (static_cast<int>(clusters.cluster_of.size()) != n)
    throw std::invalid_argument("shuffle_cluster_members: clusters do not match the subsets");
  std::vector<int> drawn(n);
  std::iota(drawn.begin(), drawn.end(), 0);
  std::shuffle(drawn.begin(), drawn.end(), rng);
  // Cluster c takes the drawn subsets at the positions of its old members: same member counts.
  std::vector<std::vector<int>> members;
  for (const auto& old : clusters.members) {
    std::vector<int> now;
    for (int i : old) now.push_back(drawn[i]);
    std::sort(now.begin(), now.end());
    members.push_back(std::move(now));
  }
  std::sort(members.begin(), members.end());  // numbered by their smallest member, as link_subsets
  SubsetClusters shuffled;
  shuffled.cluster_of.assign(n, -1);
  for (const auto& m : members) {
    const int c = shuffled.cluster_count();
    shuffled.members.push_back(m);
    shuffled.sizes.push_back(0);
    for (int i : m) {
      shuffled.cluster_of[i] = c;
      shuffled.sizes[c] += static_cast<int>(subsets[i].size());
    }
  }
  for (int size : shuffled.sizes) shuffled.largest_size = std::max(shuffled.largest_size, size);
  return shuffled;
}

SubsetClusters cluster_object_sets(const std::vector<ObjectSet>& subsets,
                                   const std::vector<std::vector<Vec2>>& paths,
                                   const SegmentRegion& region, const Phase2Parameters& params) {
  if (paths.size() != subsets.size())
    throw std::invalid_argument("cluster_object_sets: one path per subset expected");
  std::vector<std::vector<Vec2>> segments;
  segments.reserve(paths.size());
  for (const auto& path : paths) segments.push_back(segment_inside(path, region));
  return link_subsets(
      subsets, normalise_distances(dtw_distance_matrix(segments), params.distance_normalisation),
      params.cluster_link_threshold);
}

}  // namespace segman
