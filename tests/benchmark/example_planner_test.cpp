// The example external planner (tools/examples/lattice_planner.py) through the protocol: it solves
// a task its one straight carry can, and fails, with its reason, one that needs an obstacle moved.
#include "bench_process.hpp"

#include "benchmark/run_record.hpp"

#include <catch2/catch.hpp>

#include <cstdlib>
#include <map>

using namespace segman::benchmark;
using namespace segman::benchmark::testing;

TEST_CASE("example planner: the Python lattice planner through the protocol", "[benchmark][external]") {
  if (std::system("python3 -c 'import sys' >/dev/null 2>&1") != 0) {
    std::puts("SKIPPED: python3 is not installed (the example planner is a Python script)");
    return;
  }
  TempDir tmp;
  const fs::path out = tmp / "run";
  const BenchResult r =
      run_bench({"--tasks", "wall-easy,two-blocks", "--planners", "tools/examples/planners.json",
                 "--planner", "lattice", "--repeats", "1", "--timeout", "300", "--jobs", "2",
                 "--no-plots", "--out", out.string()},
                tmp.path());
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  std::map<std::string, RunRecord> rows;
  for (auto& row : read_runs_csv(out / "runs.csv").records) rows[row.run.task] = row;
  REQUIRE(rows.size() == 2);
  // Validated by the runner: a clear corridor from the object to the goal.
  CHECK(rows["wall-easy"].status == RunStatus::Solved);
  CHECK(rows["wall-easy"].pnp == 1);
  // Two Blocks' goal is walled in by obstacles: without moving them there is no carry.
  CHECK(rows["two-blocks"].status == RunStatus::Failed);
  CHECK_THAT(rows["two-blocks"].reason, Catch::StartsWith("no plan with one straight carry and no obstacle moved"));
}
