// The run list of the protocol: every (task, planner, repeat) with its seed, in a fixed order, and
// the shards a scheduler can split it into.
//
// Seed rule: seed = base_seed + repeat, repeat = 0 .. repeats-1, the same for every task and
// planner. Any row of runs.csv therefore replays alone with
//   segman_bench --scene <task> --planner <planner> --seed <seed>
// Order: repeat-major (all tasks of repeat 0, then of repeat 1, ...), then tasks in the given
// order, then planners. A partial or interrupted protocol thus covers every task early.
#pragma once

#include <cstdint>
#include <string>
#include <tuple>
#include <vector>

namespace segman::benchmark {

/// What identifies a run across sessions (resume) and shard folders (merge): task, planner,
/// repeat, seed.
using RunKey = std::tuple<std::string, std::string, int, std::uint64_t>;

/// One run of the protocol.
struct RunSpec {
  std::string task;
  std::string planner;
  int repeat = 0;
  std::uint64_t seed = 0;

  /// "<task>-<planner>-r<repeat>-s<seed>": the name of its plan and log files.
  std::string stem() const;
  RunKey key() const { return {task, planner, repeat, seed}; }
  bool operator==(const RunSpec&) const = default;
};

std::uint64_t seed_for_repeat(std::uint64_t base_seed, int repeat);

/// `--shard K/N`: the K-th (1-based) of N disjoint slices of the run list. Slices are strided
/// (position p of the full list belongs to shard p mod N + 1), so each shard gets a mix of tasks
/// and repeats and the slices take similar times. The seeds are those of the whole list.
struct Shard {
  int index = 1;
  int count = 1;
  /// Parses "K/N" with 1 <= K <= N; InputError("--shard", ...) otherwise.
  static Shard parse(const std::string& text);
  bool contains(std::size_t position) const {
    return static_cast<int>(position % static_cast<std::size_t>(count)) == index - 1;
  }
  bool whole() const { return count == 1; }
  std::string to_string() const { return std::to_string(index) + "/" + std::to_string(count); }
  bool operator==(const Shard&) const = default;
};

/// The runs of `shard` of the protocol tasks x planners x repeats, in the order above.
std::vector<RunSpec> make_run_list(const std::vector<std::string>& tasks,
                                   const std::vector<std::string>& planners, int repeats,
                                   std::uint64_t base_seed, const Shard& shard = {});

}  // namespace segman::benchmark
