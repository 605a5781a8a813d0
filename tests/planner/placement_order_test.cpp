// The placement order of multi-object scenes (planner/multi_object/placement_order.hpp) on
// hand-made precedence graphs and distances: cycles broken by the stated rule, the exact order
// checked against every permutation, the greedy order beyond the exact limit.
#include "planner/multi_object/placement_order.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <numeric>

using namespace segman;
using Why = Precedence::Why;

namespace {

/// n objects on a line at x = 1..n, each carried `carry` metres to its goal beside it, the agent
/// starting at x = 0: every distance is |x_i - x_j|.
PlacementProblem on_a_line(int n, double carry = 0.5) {
  PlacementProblem p;
  p.objects = n;
  p.carry.assign(n, carry);
  for (int i = 0; i < n; ++i) {
    p.reach_from_start.push_back(i + 1.0);
    p.reach_after.emplace_back();
    for (int j = 0; j < n; ++j) p.reach_after.back().push_back(std::abs(i - j));
  }
  return p;
}

/// The least travel over every permutation respecting `precedences` (brute force).
double best_by_brute_force(const PlacementProblem& p, const std::vector<Precedence>& precedences) {
  const auto best = best_order_by_enumeration(p, precedences);
  REQUIRE(best);
  return best->travel;
}

}  // namespace

TEST_CASE("placement order: without precedences, the nearest-first sweep along the line",
          "[planner][multi]") {
  const PlacementProblem p = on_a_line(4);
  const PlacementOrder o = choose_order(p);
  CHECK(o.order == std::vector<int>{0, 1, 2, 3});
  CHECK(o.travel == Approx(1.0 + 3.0 + 4 * 0.5));  // 1 to the first, 1 between each, 4 carries
  CHECK(o.exact);
  CHECK(o.dropped.empty());
}

TEST_CASE("placement order: a precedence changes the order, at the least travel that respects it",
          "[planner][multi]") {
  PlacementProblem p = on_a_line(4);
  // Object 3 (the farthest) must come before object 0.
  p.precedences = {{3, 0, Why::GoalOnRoute}};
  const PlacementOrder o = choose_order(p);
  CHECK(respects(4, p.precedences, o.order));
  // 1, 2, 3, 0 (2 + 1 + 1 + 3) and 3, 2, 1, 0 (4 + 1 + 1 + 1) tie at 7 m of reaching plus
  // 2 m of carries; either is optimal.
  CHECK(o.travel == Approx(best_by_brute_force(p, p.precedences)));
  CHECK(o.travel == Approx(7.0 + 2.0));
}

TEST_CASE("placement order: a cycle is broken at its ObjectOnRoute edge, then the order respects "
          "the rest", "[planner][multi]") {
  PlacementProblem p = on_a_line(3);
  // 0 -> 1 (goal on route), 1 -> 2 (goal on route), 2 -> 0 (object on route): a cycle.
  p.precedences = {{0, 1, Why::GoalOnRoute}, {1, 2, Why::GoalOnRoute}, {2, 0, Why::ObjectOnRoute}};
  const PlacementOrder o = choose_order(p);
  REQUIRE(o.dropped.size() == 1);
  CHECK(o.dropped[0] == Precedence{2, 0, Why::ObjectOnRoute});
  CHECK(o.kept.size() == 2);
  CHECK(o.order == std::vector<int>{0, 1, 2});

  // All of one kind: the one listed last goes.
  std::vector<Precedence> dropped;
  const auto kept = break_cycles(
      3, {{0, 1, Why::GoalOnRoute}, {1, 2, Why::GoalOnRoute}, {2, 0, Why::GoalOnRoute}}, &dropped);
  CHECK(dropped == std::vector<Precedence>{{2, 0, Why::GoalOnRoute}});
  CHECK(kept.size() == 2);
  // Two cycles sharing no edge: one edge of each goes; self-loops and duplicates say nothing.
  dropped.clear();
  const auto two = break_cycles(4,
                                {{0, 1, Why::GoalOnRoute}, {1, 0, Why::GoalOnRoute},
                                 {2, 3, Why::GoalOnRoute}, {3, 2, Why::ObjectOnRoute},
                                 {2, 2, Why::GoalOnRoute}, {0, 1, Why::ObjectOnRoute}},
                                &dropped);
  CHECK(dropped == std::vector<Precedence>{{1, 0, Why::GoalOnRoute}, {3, 2, Why::ObjectOnRoute}});
  CHECK(two == std::vector<Precedence>{{0, 1, Why::GoalOnRoute}, {2, 3, Why::GoalOnRoute}});
}

TEST_CASE("placement order: exact on every small graph, against brute force", "[planner][multi]") {
  // Irregular distances (a fixed pseudo-random table) and a chain of precedences 4 -> 2 -> 0.
  PlacementProblem p;
  p.objects = 5;
  p.precedences = {{4, 2, Why::GoalOnRoute}, {2, 0, Why::ObjectOnRoute}};
  unsigned state = 7;
  const auto draw = [&state] {
    state = state * 1103515245u + 12345u;
    return 0.5 + (state >> 16 & 0x3ff) / 256.0;
  };
  for (int i = 0; i < p.objects; ++i) {
    p.reach_from_start.push_back(draw());
    p.carry.push_back(draw());
    p.reach_after.emplace_back();
    for (int j = 0; j < p.objects; ++j) p.reach_after.back().push_back(draw());
  }
  const PlacementOrder o = choose_order(p);
  CHECK(o.exact);
  CHECK(respects(5, p.precedences, o.order));
  CHECK(o.travel == Approx(best_by_brute_force(p, p.precedences)));
  // 5! = 120 orders; 4 before 2 before 0 holds in 120 / 3! = 20 of them.
  CHECK(best_order_by_enumeration(p, p.precedences)->orders == 20);
}

TEST_CASE("placement order: beyond the exact limit, the nearest available object next",
          "[planner][multi]") {
  PlacementProblem p = on_a_line(kExactPlacementLimit + 2);
  p.precedences = {{5, 0, Why::GoalOnRoute}};
  const PlacementOrder o = choose_order(p);
  CHECK_FALSE(o.exact);
  CHECK(respects(p.objects, p.precedences, o.order));
  // 0 must wait for 5: the sweep goes 1, 2, ..., to the far end (each next one 1 m away, 0 at
  // least 5 m), and comes back for 0 last.
  std::vector<int> expected(p.objects - 1);
  std::iota(expected.begin(), expected.end(), 1);
  expected.push_back(0);
  CHECK(o.order == expected);
}
