#include "planner/phase2/node_score.hpp"

#include <cmath>
#include <stdexcept>

namespace segman {

namespace {

void check(const NodeStats& node) {
  if (node.visits < 1) throw std::invalid_argument("node score: visits must be >= 1");
  if (node.object_set_size < 1) throw std::invalid_argument("node score: empty object set");
}

/// The exploration term both variants share: factor * sqrt(1 / V_n).
double exploration(double factor, int visits) { return factor * std::sqrt(1.0 / visits); }

}  // namespace

double paper_node_score(const NodeStats& node, const Phase2Parameters& params) {
  check(node);
  const double reachability = params.score_reachability ? node.reachable_objects + 1.0 : 1.0;  // S_r(n) = r + 1
  const double set_factor = params.score_subset_weight ? 1.0 / node.object_set_size : 1.0;
  const double cluster = params.score_subset_weight ? node.cluster_ratio : 1.0;
  const double inner = reachability * node.configuration_score * set_factor;
  return (params.score_exploration ? exploration(params.paper_alpha, node.visits) : 0.0) +
         std::pow(params.paper_gamma, node.visits) * cluster * inner * inner;
}

double reference_node_score(const NodeStats& node, const Phase2Parameters& params) {
  check(node);
  const double multiplier = params.score_reachability ? 1.0 + node.reachable_other_objects : 1.0;
  const double weight = params.score_subset_weight ? node.subset_weight : 1.0;
  const double exploitation = node.configuration_score * std::sqrt(weight) * multiplier;
  return exploitation * exploitation +
         (params.score_exploration ? exploration(params.reference_exploration, node.visits) : 0.0);
}

double node_score(const NodeStats& node, const Phase2Parameters& params) {
  switch (params.node_score_variant) {
    case NodeScoreVariant::Paper:
      return paper_node_score(node, params);
    case NodeScoreVariant::Reference:
      break;
  }
  return reference_node_score(node, params);
}

std::optional<std::size_t> select_best(const std::vector<double>& scores) {
  std::optional<std::size_t> best;
  for (std::size_t i = 0; i < scores.size(); ++i) {
    if (std::isnan(scores[i])) continue;
    if (!best || scores[i] > scores[*best]) best = i;  // strict: the lowest index wins ties
  }
  return best;
}

std::optional<std::size_t> select_best(const std::vector<NodeStats>& nodes,
                                       const Phase2Parameters& params) {
  std::vector<double> scores;
  scores.reserve(nodes.size());
  for (const NodeStats& node : nodes) scores.push_back(node_score(node, params));
  return select_best(scores);
}

}  // namespace segman
