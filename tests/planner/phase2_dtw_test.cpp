// DTW (paper IV-B.2, ref. [27]) against distances worked out by hand.
#include "planner/phase2/dtw.hpp"

#include <catch2/catch.hpp>

#include <cmath>

using segman::Vec2;
using segman::dtw_distance;

TEST_CASE("DTW warps a 3-point line onto its 2-point version", "[phase2][dtw]") {
  // a = (0,0) (1,0) (2,0), b = (0,0) (2,0). Costs |a_i - b_j|: row a0: 0 2, a1: 1 1, a2: 2 0.
  // D: row a0: 0 2; a1: 1 1+min(2,1,0)=1; a2: 2+1=3 0+min(1,3,1)=1.  DTW = 1 (a1 pays 1).
  const std::vector<Vec2> a = {{0, 0}, {1, 0}, {2, 0}};
  const std::vector<Vec2> b = {{0, 0}, {2, 0}};
  CHECK(dtw_distance(a, b) == Approx(1.0).margin(1e-12));
  CHECK(dtw_distance(b, a) == Approx(1.0).margin(1e-12));  // symmetric
}

TEST_CASE("DTW of a zig-zag against a straight pair", "[phase2][dtw]") {
  // a = (0,0) (1,1) (2,0), b = (0,1) (2,1). Costs: a0: 1 sqrt5; a1: 1 1; a2: sqrt5 1.
  // D: a0: 1, 1+sqrt5; a1: 2, 1+min(1+sqrt5, 2, 1)=2; a2: 2+sqrt5, 1+min(2, 2+sqrt5, 2)=3.
  const std::vector<Vec2> a = {{0, 0}, {1, 1}, {2, 0}};
  const std::vector<Vec2> b = {{0, 1}, {2, 1}};
  CHECK(dtw_distance(a, b) == Approx(3.0).margin(1e-12));
  CHECK(dtw_distance(b, a) == Approx(3.0).margin(1e-12));
}

TEST_CASE("DTW of one point is the sum of its distances", "[phase2][dtw]") {
  const std::vector<Vec2> a = {{0, 0}};
  const std::vector<Vec2> b = {{3, 4}, {0, 1}, {0, -2}};
  CHECK(dtw_distance(a, b) == Approx(5.0 + 1.0 + 2.0).margin(1e-12));
}

TEST_CASE("DTW of identical and of empty sequences", "[phase2][dtw]") {
  const std::vector<Vec2> a = {{0.5, 0.25}, {1, 2}, {-3, 1}};
  CHECK(dtw_distance(a, a) == 0.0);
  CHECK(dtw_distance({}, {}) == 0.0);
  CHECK(std::isinf(dtw_distance(a, {})));
  CHECK(std::isinf(dtw_distance({}, a)));
}

TEST_CASE("DTW of a parallel shift is the number of points times the shift", "[phase2][dtw]") {
  // Every pair is at least 0.3 apart and any alignment matches at least max(n, m) = 4 pairs.
  const std::vector<Vec2> a = {{0, 0}, {0.1, 0}, {0.2, 0}, {0.3, 0}};
  std::vector<Vec2> b;
  for (const Vec2& p : a) b.push_back(p + Vec2(0, 0.3));
  CHECK(dtw_distance(a, b) == Approx(1.2).margin(1e-12));
}
