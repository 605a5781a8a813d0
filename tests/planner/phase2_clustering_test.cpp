// Path-segment clustering and subset scores S_o (paper IV-B.2).
#include "planner/phase2/object_set_clustering.hpp"
#include "planner/phase2/subset_scores.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

using namespace segman;

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();

Eigen::MatrixXd symmetric3(double d01, double d02, double d12) {
  Eigen::MatrixXd d(3, 3);
  d << 0, d01, d02, d01, 0, d12, d02, d12, 0;
  return d;
}
}  // namespace

TEST_CASE("the segment region is the bounding box of the obstacle squares", "[phase2][cluster]") {
  const SegmentRegion region = SegmentRegion::around({{0, 0}, {1, 0.2}}, 0.5);
  CHECK(region.min.x() == Approx(-0.5));
  CHECK(region.min.y() == Approx(-0.5));
  CHECK(region.max.x() == Approx(1.5));
  CHECK(region.max.y() == Approx(0.7));
  CHECK(region.contains({1.5, 0.7}));   // boundary included
  CHECK(region.contains({1.2, -0.4}));  // in the bounding box, in neither square
  CHECK_FALSE(region.contains({1.51, 0}));
}

TEST_CASE("the segment is the longest run of points inside, the first on ties",
          "[phase2][cluster]") {
  const SegmentRegion region{{0, 0}, {1, 1}};
  //                 in       in      out     in      in      in      out      in      in      in
  const std::vector<Vec2> path = {{0.1, 0.1}, {0.2, 0.2}, {2, 2},     {0.3, 0.3}, {0.4, 0.4},
                                  {0.5, 0.5}, {-1, 0.5},  {0.6, 0.6}, {0.7, 0.7}, {0.8, 0.8}};
  const std::vector<Vec2> expected = {{0.3, 0.3}, {0.4, 0.4}, {0.5, 0.5}};
  CHECK(segment_inside(path, region) == expected);
  CHECK(segment_inside({{5, 5}, {6, 6}}, region).empty());
  CHECK(segment_inside({}, region).empty());
  CHECK(segment_inside({{5, 5}, {0.5, 0.5}}, region) == std::vector<Vec2>{{0.5, 0.5}});
}

TEST_CASE("DTW matrices are normalised like the reference or by the largest entry",
          "[phase2][cluster]") {
  const Eigen::MatrixXd d = symmetric3(2, 4, 3);
  const Eigen::MatrixXd by_max = normalise_distances(d, DistanceNormalisation::MaxEntry);
  CHECK(by_max(0, 1) == Approx(0.5));
  CHECK(by_max(0, 2) == Approx(1.0));
  CHECK(by_max(1, 2) == Approx(0.75));
  CHECK(by_max(2, 1) == Approx(0.75));
  CHECK(by_max(1, 1) == 0.0);
  // *ref*: (d - 2) / (4 - 2), 2 being the smallest non-zero entry; the diagonal maps to -1
  // (never used: a subset is not linked with itself).
  const Eigen::MatrixXd ref = normalise_distances(d, DistanceNormalisation::MinMaxNonZero);
  CHECK(ref(0, 1) == Approx(0.0).margin(1e-12));
  CHECK(ref(0, 2) == Approx(1.0));
  CHECK(ref(1, 2) == Approx(0.5));
  CHECK(ref(0, 0) == Approx(-1.0));
}

TEST_CASE("two subsets: the reference keeps the raw distance", "[phase2][cluster]") {
  Eigen::MatrixXd d(2, 2);
  d << 0, 0.2, 0.2, 0;
  const Eigen::MatrixXd ref = normalise_distances(d, DistanceNormalisation::MinMaxNonZero);
  CHECK(ref(0, 1) == Approx(0.2));  // max == min: unnormalised, so 0.2 m < 0.25 links them
  CHECK(link_subsets({{1}, {1, 2}}, ref, 0.25).cluster_count() == 1);
  const Eigen::MatrixXd by_max = normalise_distances(d, DistanceNormalisation::MaxEntry);
  CHECK(by_max(0, 1) == Approx(1.0));
  CHECK(link_subsets({{1}, {1, 2}}, by_max, 0.25).cluster_count() == 2);
}

TEST_CASE("infinite distances stay out of the normalisation", "[phase2][cluster]") {
  const Eigen::MatrixXd d = symmetric3(1, kInf, 3);
  const Eigen::MatrixXd n = normalise_distances(d, DistanceNormalisation::MaxEntry);
  CHECK(n(0, 1) == Approx(1.0 / 3.0));
  CHECK(n(1, 2) == Approx(1.0));
  CHECK(std::isinf(n(0, 2)));
}

TEST_CASE("linking is transitive: a chain is one cluster", "[phase2][cluster]") {
  // 0~1 (0.1), 1~2 (0.2), 0 and 2 far apart (0.9), 3 alone.
  Eigen::MatrixXd d = Eigen::MatrixXd::Constant(4, 4, 0.9);
  d.diagonal().setZero();
  d(0, 1) = d(1, 0) = 0.1;
  d(1, 2) = d(2, 1) = 0.2;
  const SubsetClusters c = link_subsets({{5}, {5, 6}, {5, 6, 7}, {8}}, d, 0.25);
  REQUIRE(c.cluster_count() == 2);
  CHECK(c.members[0] == std::vector<int>{0, 1, 2});
  CHECK(c.members[1] == std::vector<int>{3});
  CHECK(c.cluster_of == std::vector<int>{0, 0, 0, 1});
  CHECK(c.sizes == std::vector<int>{1 + 2 + 3, 1});
  CHECK(c.largest_size == 6);
  CHECK(c.size_ratio(3) == Approx(1.0 / 6.0));
}

TEST_CASE("three hand-made paths cluster into the expected components", "[phase2][cluster]") {
  // Subsets {a}, {a, b}, {b} with a = body 1, b = body 2. The paths of {a} and {a, b} run 5 cm
  // apart, the path of {b} 1 m away. Each path also has points far outside the region, which
  // the segment extraction must drop: the segments are the three middle points.
  const std::vector<ObjectSet> subsets = {{1}, {1, 2}, {2}};
  auto path = [](double y) {
    return std::vector<Vec2>{{-3, y}, {0, y}, {1, y}, {2, y}, {5, y}};
  };
  const std::vector<std::vector<Vec2>> paths = {path(0.0), path(0.05), path(1.0)};
  const SegmentRegion region = SegmentRegion::around({{1, 0.5}}, 1.5);  // [-0.5, 2.5] x [-1, 2]

  // Segments of three points each, parallel: DTW = 3 * offset (every pair is at least the
  // offset apart, and an alignment has at least 3 pairs): 0.15, 3, 2.85.
  std::vector<std::vector<Vec2>> segments;
  for (const auto& p : paths) segments.push_back(segment_inside(p, region));
  const Eigen::MatrixXd d = dtw_distance_matrix(segments);
  CHECK(d(0, 1) == Approx(0.15));
  CHECK(d(0, 2) == Approx(3.0));
  CHECK(d(1, 2) == Approx(2.85));

  Phase2Parameters params;  // *ref*: min-max -> 0, 1, 2.7/2.85 = 0.947; threshold 0.25
  const SubsetClusters clusters = cluster_object_sets(subsets, paths, region, params);
  REQUIRE(clusters.cluster_count() == 2);
  CHECK(clusters.members[0] == std::vector<int>{0, 1});
  CHECK(clusters.members[1] == std::vector<int>{2});
  CHECK(clusters.sizes == std::vector<int>{3, 1});

  params.distance_normalisation = DistanceNormalisation::MaxEntry;  // 0.05, 1, 0.95: same
  CHECK(cluster_object_sets(subsets, paths, region, params).members == clusters.members);

  // S_o = (1/|o_set|)^2 sqrt(|C| / max |C|): {a}: 1 * 1, {a, b}: 1/4 * 1, {b}: 1 * sqrt(1/3).
  SubsetScores scores(subsets, clusters, params.reselection_discount);
  CHECK(scores.weight(0) == Approx(1.0));
  CHECK(scores.weight(1) == Approx(0.25));
  CHECK(scores.weight(2) == Approx(std::sqrt(1.0 / 3.0)));
  CHECK(scores.cluster_ratio(2) == Approx(1.0 / 3.0));

  // Re-selection discount 0.8, twice.
  scores.discount(0);
  scores.discount(0);
  CHECK(scores.weight(0) == Approx(0.64));
  CHECK(scores.selections(0) == 2);
  CHECK(scores.weight(1) == Approx(0.25));  // the others keep theirs
}
