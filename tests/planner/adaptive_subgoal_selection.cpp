// Algorithm 1 against a scripted feasibility oracle; expected sequences worked out by hand from
// the paper's pseudocode (step_max = |path| - 1, start at step_max, theta = 3).
#include "planner/phase1/adaptive_subgoal_selection.hpp"

#include <catch2/catch.hpp>

using segman::select_subgoals_adaptively;

namespace {
const auto never_stop = [] { return false; };
}

TEST_CASE("Algorithm 1: halves on failure, doubles after theta successes", "[alg1]") {
  // 9 waypoints; a pick-and-place can span at most 2 waypoints.
  //   try 8 (span 8) fail -> step 4;  try 4 (span 4) fail -> step 2;  try 2 ok (beta 1)
  //   try 4 ok (beta 2);  try 6 ok (beta 3 -> step 4);  try min(6+4,8)=8 (span 2) ok: goal.
  const auto result = select_subgoals_adaptively(
      9, 3, [](int from, int to) { return to - from <= 2; }, never_stop);
  CHECK(result.reached_goal);
  CHECK(result.tried == std::vector<int>{8, 4, 2, 4, 6, 8});
  CHECK(result.reached == std::vector<int>{2, 4, 6, 8});
}

TEST_CASE("Algorithm 1: fails once a step of 1 fails", "[alg1]") {
  // 5 waypoints, nothing feasible: 4 (step 4) -> 2 (step 2) -> 1 (step 1) -> return None.
  const auto result =
      select_subgoals_adaptively(5, 3, [](int, int) { return false; }, never_stop);
  CHECK_FALSE(result.reached_goal);
  CHECK(result.tried == std::vector<int>{4, 2, 1});
  CHECK(result.reached.empty());
}

TEST_CASE("Algorithm 1: a failure resets beta and retries from the last reached waypoint",
          "[alg1]") {
  // 11 waypoints (step_max 10); span <= 3 feasible, except that waypoint 7 is never reachable.
  //   10 fail (step 5) -> 5 fail (step 2) -> 2 ok b1 -> 4 ok b2 -> 6 ok b3 (step 4)
  //   -> 10 fail (span 4; b0, step 2) -> 8 ok b1 -> 10 ok b2: goal.
  const auto result = select_subgoals_adaptively(
      11, 3, [](int from, int to) { return to - from <= 3 && to != 7; }, never_stop);
  CHECK(result.reached_goal);
  CHECK(result.tried == std::vector<int>{10, 5, 2, 4, 6, 10, 8, 10});
  CHECK(result.reached == std::vector<int>{2, 4, 6, 8, 10});
}

TEST_CASE("Algorithm 1: the goal directly when it is feasible", "[alg1]") {
  const auto result =
      select_subgoals_adaptively(30, 3, [](int, int) { return true; }, never_stop);
  CHECK(result.reached_goal);
  CHECK(result.tried == std::vector<int>{29});
}

TEST_CASE("Algorithm 1: stops when asked, before the next attempt", "[alg1]") {
  int attempts = 0;
  const auto result = select_subgoals_adaptively(
      9, 3, [&](int, int) { ++attempts; return false; }, [&] { return attempts >= 2; });
  CHECK(result.stopped);
  CHECK_FALSE(result.reached_goal);
  CHECK(attempts == 2);
}

TEST_CASE("Algorithm 1: a one-point path is already at the goal", "[alg1]") {
  const auto result = select_subgoals_adaptively(1, 3, [](int, int) { return false; }, never_stop);
  CHECK(result.reached_goal);
  CHECK(result.tried.empty());
}

TEST_CASE("H-MaP's rule: every waypoint in order, stopping at the first infeasible one",
          "[alg1][hmap]") {
  std::vector<std::pair<int, int>> calls;
  const auto all = segman::select_every_subgoal(
      5, [&](int from, int to) { calls.emplace_back(from, to); return true; }, never_stop);
  CHECK(all.reached_goal);
  CHECK(all.tried == std::vector<int>{1, 2, 3, 4});
  CHECK(all.reached == std::vector<int>{1, 2, 3, 4});
  CHECK(calls == std::vector<std::pair<int, int>>{{0, 1}, {1, 2}, {2, 3}, {3, 4}});

  const auto stuck =
      segman::select_every_subgoal(6, [](int, int to) { return to != 3; }, never_stop);
  CHECK_FALSE(stuck.reached_goal);
  CHECK(stuck.tried == std::vector<int>{1, 2, 3});
  CHECK(stuck.reached == std::vector<int>{1, 2});
}
