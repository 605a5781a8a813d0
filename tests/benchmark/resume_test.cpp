// Resume after an interruption yields exactly the expected rows, none duplicated .
#include "bench_process.hpp"

#include "benchmark/csv.hpp"
#include "benchmark/run_record.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <set>

using namespace segman::benchmark;
using namespace segman::benchmark::testing;

namespace {

using Key = RunKey;

std::set<Key> keys_of(const std::vector<RunRecord>& records) {
  std::set<Key> keys;
  for (const auto& r : records) keys.insert(r.run.key());
  return keys;
}

/// Waits (up to a minute) until `file` has at least `lines` lines.
bool wait_for_lines(const fs::path& file, int lines) {
  for (int i = 0; i < 600; ++i) {
    if (line_count(file) >= lines) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  return false;
}

}  // namespace

TEST_CASE("resume: Ctrl-C keeps the finished rows, --resume runs exactly the rest", "[benchmark]") {
  TempDir tmp;
  const fs::path out = tmp / "run";
  // Run list (jobs 1): r0 fail, r0 hang, r1 fail, r1 hang. Interrupt while r0's hang runs (its
  // 4 s timeout leaves a loaded machine ample margin for the interruption to land first).
  BenchProcess runner({"--tasks", "corner", "--planner", "diag-fail,diag-hang", "--repeats", "2",
                       "--timeout", "4", "--jobs", "1", "--out", out.string()},
                      tmp.path());
  REQUIRE(wait_for_lines(out / "runs.csv", 2));  // header + r0 fail
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  runner.signal(SIGINT);
  CHECK(runner.wait() == 128 + SIGINT);
  const std::string err = runner.err();
  CHECK_THAT(err, Catch::Contains("interrupted by SIGINT"));
  CHECK_THAT(err, Catch::Contains("segman_bench --resume " + out.string()));

  const auto before = read_runs_csv(out / "runs.csv").records;
  REQUIRE(before.size() == 1);  // the hang in flight is not recorded
  CHECK(before[0].run == RunSpec{"corner", "diag-fail", 0, 1});
  const std::string first_row = runs_csv_line(before[0]);

  const BenchResult resumed = run_bench({"--resume", out.string(), "--jobs", "1"}, tmp.path());
  INFO(resumed.err);
  REQUIRE(resumed.exit_code == 0);
  const auto after = read_runs_csv(out / "runs.csv").records;
  REQUIRE(after.size() == 4);
  CHECK(keys_of(after) == std::set<Key>{{"corner", "diag-fail", 0, 1},
                                        {"corner", "diag-hang", 0, 1},
                                        {"corner", "diag-fail", 1, 2},
                                        {"corner", "diag-hang", 1, 2}});
  CHECK(runs_csv_line(after[0]) == first_row);  // kept as it was, not run again
  for (const auto& r : after)
    CHECK(r.status == (r.run.planner == "diag-fail" ? RunStatus::Failed : RunStatus::Timeout));
  // The manifest records the resume session; the table counts each run once.
  CHECK_THAT(read_text(out / "manifest.json"), Catch::Contains("\"--resume\""));
  CHECK_THAT(read_text(out / "table.md"), Catch::Contains("4 runs, 2 failed, 2 timeout."));
}

TEST_CASE("resume: a runs.csv cut mid-row by a kill -9 is completed, none duplicated",
          "[benchmark]") {
  TempDir tmp;
  const fs::path out = tmp / "run";
  const BenchResult full = run_bench({"--tasks", "corner,wall", "--planner", "diag-fail",
                                      "--repeats", "3", "--jobs", "2", "--out", out.string()},
                                     tmp.path());
  REQUIRE(full.exit_code == 0);
  const auto complete = read_runs_csv(out / "runs.csv").records;
  REQUIRE(complete.size() == 6);

  // What a killed runner leaves: two whole rows and half of a third.
  const std::string third = runs_csv_line(complete[2]);
  {
    std::ofstream csv(out / "runs.csv", std::ios::trunc);
    csv << csv_line(runs_csv_columns()) << runs_csv_line(complete[0]) << runs_csv_line(complete[1])
        << third.substr(0, third.size() / 2);
  }
  const BenchResult resumed = run_bench({"--resume", out.string()}, tmp.path());
  INFO(resumed.err);
  REQUIRE(resumed.exit_code == 0);
  const auto after = read_runs_csv(out / "runs.csv").records;
  REQUIRE(after.size() == 6);
  CHECK(keys_of(after) == keys_of(complete));
  CHECK(runs_csv_line(after[0]) == runs_csv_line(complete[0]));
  CHECK(runs_csv_line(after[1]) == runs_csv_line(complete[1]));

  // Resuming a finished protocol runs nothing and changes no row.
  const std::string finished = read_text(out / "runs.csv");
  REQUIRE(run_bench({"--resume", out.string()}, tmp.path()).exit_code == 0);
  CHECK(read_text(out / "runs.csv") == finished);
}
