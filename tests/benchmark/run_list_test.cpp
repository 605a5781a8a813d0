// The run list: seeds, order and shards (benchmark/run_list.hpp).
#include "benchmark/run_list.hpp"
#include "scene/input_error.hpp"

#include <catch2/catch.hpp>

#include <set>

using namespace segman::benchmark;

TEST_CASE("run list: seed = base + repeat, repeat-major order", "[benchmark]") {
  const auto runs = make_run_list({"corner", "wall"}, {"p", "q"}, 3, 7);
  REQUIRE(runs.size() == 12);
  // Repeat 0: corner p, corner q, wall p, wall q; then repeat 1 ...
  CHECK(runs[0] == RunSpec{"corner", "p", 0, 7});
  CHECK(runs[1] == RunSpec{"corner", "q", 0, 7});
  CHECK(runs[2] == RunSpec{"wall", "p", 0, 7});
  CHECK(runs[4] == RunSpec{"corner", "p", 1, 8});
  CHECK(runs[11] == RunSpec{"wall", "q", 2, 9});
  CHECK(runs[11].stem() == "wall-q-r2-s9");
}

TEST_CASE("run list: the default base seed gives the repeats seeds 1..10", "[benchmark]") {
  const auto runs = make_run_list({"corner"}, {"segman"}, 10, 1);
  REQUIRE(runs.size() == 10);
  CHECK(runs.front().seed == 1);
  CHECK(runs.back().seed == 10);
}

TEST_CASE("run list: 3 shards are disjoint, cover the list and keep its seeds", "[benchmark]") {
  const auto whole = make_run_list({"a", "b", "c", "d", "e"}, {"p"}, 2, 1);  // 10 runs
  std::set<RunKey> seen;
  std::size_t total = 0;
  for (int k = 1; k <= 3; ++k) {
    const auto shard = make_run_list({"a", "b", "c", "d", "e"}, {"p"}, 2, 1, Shard{k, 3});
    total += shard.size();
    for (const auto& r : shard) CHECK(seen.insert(r.key()).second);
  }
  CHECK(total == whole.size());
  for (const auto& r : whole) CHECK(seen.count(r.key()) == 1);
  // Strided: shard 2/3 holds positions 1, 4, 7 of the whole list.
  const auto second = make_run_list({"a", "b", "c", "d", "e"}, {"p"}, 2, 1, Shard{2, 3});
  REQUIRE(second.size() == 3);
  CHECK(second[0] == whole[1]);
  CHECK(second[1] == whole[4]);
  CHECK(second[2] == RunSpec{"c", "p", 1, 2});  // position 7 = repeat 1, task c
}

TEST_CASE("run list: --shard K/N parsing", "[benchmark]") {
  CHECK(Shard::parse("2/5") == Shard{2, 5});
  CHECK(Shard::parse("1/1").whole());
  for (const char* bad : {"0/3", "4/3", "3", "a/b", "1/", "/2", "1/0", "-1/2", "1/2x", ""})
    CHECK_THROWS_AS(Shard::parse(bad), segman::InputError);
}
