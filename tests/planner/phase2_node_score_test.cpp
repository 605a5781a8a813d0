// Node scores (paper eq. 2 and the reference's variant) and node selection over the forest.
#include "planner/phase2/node_score.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

using namespace segman;


TEST_CASE("paper eq. 2 against a hand-computed value", "[phase2][score]") {
  Phase2Parameters params;  // alpha 0.3, gamma 0.8
  NodeStats n;
  n.object_set_size = 2;
  n.visits = 4;
  n.configuration_score = 3.0;
  n.reachable_objects = 1;  // S_r = 2
  n.cluster_ratio = 0.5;
  // 0.3 sqrt(1/4) + 0.8^4 * 0.5 * ((1/2) * 2 * 3)^2 = 0.15 + 0.4096 * 0.5 * 9 = 1.9932
  CHECK(paper_node_score(n, params) == Approx(1.9932).epsilon(1e-12));
  n.visits = 1;  // 0.3 + 0.8 * 0.5 * 9 = 3.9
  CHECK(paper_node_score(n, params) == Approx(3.9).epsilon(1e-12));
  params.paper_alpha = 1.0;
  params.paper_gamma = 0.5;  // 1 + 0.5 * 0.5 * 9 = 3.25
  CHECK(paper_node_score(n, params) == Approx(3.25).epsilon(1e-12));
}

TEST_CASE("the reference's node score against a hand-computed value", "[phase2][score]") {
  const Phase2Parameters params;  // c0 = 0.3
  NodeStats n;
  n.object_set_size = 2;
  n.visits = 1;
  n.configuration_score = 2.0;
  n.subset_weight = 0.25;          // (1/2)^2 * sqrt(1)
  n.reachable_other_objects = 1;   // multiplier 2
  // (2 * sqrt(0.25) * 2)^2 + 0.3 * sqrt(1) = 4 + 0.3
  CHECK(reference_node_score(n, params) == Approx(4.3).epsilon(1e-12));
  n.visits = 9;                    // 4 + 0.3 / 3 = 4.1
  CHECK(reference_node_score(n, params) == Approx(4.1).epsilon(1e-12));
  n.reachable_other_objects = 0;   // (2 * 0.5)^2 + 0.1 = 1.1
  CHECK(reference_node_score(n, params) == Approx(1.1).epsilon(1e-12));
  CHECK(node_score(n, params) == reference_node_score(n, params));  // the default variant
  Phase2Parameters paper = params;
  paper.node_score_variant = NodeScoreVariant::Paper;
  CHECK(node_score(n, paper) == paper_node_score(n, paper));
  CHECK(node_score(n, paper) != node_score(n, params));
}

TEST_CASE("bad node statistics are rejected", "[phase2][score]") {
  const Phase2Parameters params;
  NodeStats n;
  n.visits = 0;
  CHECK_THROWS_AS(reference_node_score(n, params), std::invalid_argument);
  n.visits = 1;
  n.object_set_size = 0;
  CHECK_THROWS_AS(paper_node_score(n, params), std::invalid_argument);
}

TEST_CASE("select_best picks the best node of the forest", "[phase2][score]") {
  Phase2Parameters params;
  // A: small set, good LOG, visited often; B: a fresh node of a bigger set; C: fresh, bad LOG.
  NodeStats a;  // ref: (1.5 * 1 * 1)^2 + 0.3 / 2 = 2.4;   paper: 0.15 + 0.8^4 * (1 * 1.5)^2 = 1.0716
  a.object_set_size = 1;
  a.visits = 4;
  a.configuration_score = 1.5;
  a.subset_weight = 1.0;
  a.reachable_objects = 0;
  NodeStats b;  // ref: (2 * 0.5 * 1)^2 + 0.3 = 1.3;         paper: 0.3 + 0.8 * (0.5 * 3 * 2)^2 = 7.5
  b.object_set_size = 2;
  b.visits = 1;
  b.configuration_score = 2.0;
  b.subset_weight = 0.25;
  b.reachable_objects = 2;
  NodeStats c;  // ref: (0.1)^2 + 0.3 = 0.31;               paper: 0.3 + 0.8 * 0.01 = 0.308
  c.configuration_score = 0.1;
  const std::vector<NodeStats> forest = {c, a, b};
  CHECK(reference_node_score(a, params) == Approx(2.4));
  CHECK(*select_best(forest, params) == 1);
  params.node_score_variant = NodeScoreVariant::Paper;
  CHECK(paper_node_score(b, params) == Approx(7.5));
  CHECK(*select_best(forest, params) == 2);
}

TEST_CASE("select_best: ties go to the lowest index, NaN never wins, empty forest",
          "[phase2][score]") {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  CHECK(*select_best(std::vector<double>{1.0, 3.0, 2.0, 3.0}) == 1);
  CHECK(*select_best(std::vector<double>{nan, 0.5, nan}) == 1);
  CHECK_FALSE(select_best(std::vector<double>{}));
  CHECK_FALSE(select_best(std::vector<double>{nan}));
  CHECK_FALSE(select_best(std::vector<NodeStats>{}, Phase2Parameters{}));
}
