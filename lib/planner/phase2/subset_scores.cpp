#include "planner/phase2/subset_scores.hpp"

#include <cmath>
#include <stdexcept>

namespace segman {

SubsetScores::SubsetScores(const std::vector<ObjectSet>& subsets, const SubsetClusters& clusters,
                           double reselection_discount)
    : reselection_discount_(reselection_discount) {
  if (clusters.cluster_of.size() != subsets.size())
    throw std::invalid_argument("SubsetScores: clusters do not match the subsets");
  const int n = static_cast<int>(subsets.size());
  weights_.resize(n);
  ratios_.resize(n);
  selections_.assign(n, 0);
  for (int i = 0; i < n; ++i) {
    if (subsets[i].empty()) throw std::invalid_argument("SubsetScores: empty object set");
    const double inverse_size = 1.0 / static_cast<double>(subsets[i].size());
    ratios_[i] = clusters.size_ratio(i);
    weights_[i] = inverse_size * inverse_size * std::sqrt(ratios_[i]);
  }
}

void SubsetScores::discount(int subset) {
  weights_.at(subset) *= reselection_discount_;
  ++selections_.at(subset);
}

}  // namespace segman
