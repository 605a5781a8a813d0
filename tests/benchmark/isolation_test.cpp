// Isolation: a crash, a hang and a failure are each recorded with their status while the
// other runs complete; the hang is cut at its timeout, as measured by the runner's own clock.
// End to end through the built segman_bench, on the small Corner scene.
#include "bench_process.hpp"

#include "benchmark/run_record.hpp"

#include <catch2/catch.hpp>

#include <cstdlib>
#include <map>
#include <string>

using namespace segman::benchmark;
using namespace segman::benchmark::testing;

namespace {

/// The peak memory a run that plans nothing stays under. In the sanitizer build every process
/// also carries ASan's shadow memory and allocator state (docs/testing.md, "Sanitizers"): there
/// diag-fail peaked at 143.5 MiB where Release needs under 128, and diag-oom at 390 MiB.
#ifdef SEGMAN_SANITIZE
constexpr double kIdleRunMiB = 256.0;
#else
constexpr double kIdleRunMiB = 128.0;
#endif

}  // namespace

TEST_CASE("isolation: crash, hang, failure and invalid plan each get their status", "[benchmark]") {
  TempDir tmp;
  const fs::path out = tmp / "run";
  constexpr double kTimeout = 2.0;
  const BenchResult result = run_bench(
      {"--tasks", "corner", "--planner", "diag-crash,diag-hang,diag-fail,diag-invalid",
       "--repeats", "2", "--timeout", "2", "--jobs", "2", "--out", out.string()},
      tmp.path());
  INFO(result.err);
  REQUIRE(result.exit_code == 0);
  const auto records = read_runs_csv(out / "runs.csv").records;
  REQUIRE(records.size() == 8);  // every run recorded, the hangs and crashes included

  const std::map<std::string, RunStatus> expected{{"diag-crash", RunStatus::Crashed},
                                                  {"diag-hang", RunStatus::Timeout},
                                                  {"diag-fail", RunStatus::Failed},
                                                  {"diag-invalid", RunStatus::Invalid}};
  std::map<std::string, int> per_planner;
  for (const auto& r : records) {
    INFO(r.run.stem() << ": " << to_string(r.status) << " (" << r.reason << ")");
    ++per_planner[r.run.planner];
    CHECK(r.run.seed == 1 + static_cast<std::uint64_t>(r.run.repeat));
    CHECK(r.status == expected.at(r.run.planner));
    CHECK(r.peak_rss_mib > 0.0);
    if (r.run.planner == "diag-crash") CHECK_THAT(r.reason, Catch::Contains("SIGABRT"));
    if (r.run.planner == "diag-fail") CHECK(r.reason == "diag-fail gives up on purpose");
    if (r.run.planner == "diag-hang") {
      // Cut at the timeout by the runner's clock, never waited on much past it (generous bound).
      CHECK(r.wall_s >= kTimeout);
      CHECK(r.wall_s < kTimeout + 10.0);
    }
    if (r.run.planner == "diag-invalid") {
      // Its plan is kept for inspection, and the validator's reason recorded.
      CHECK(r.plan_file == "plans/" + r.run.stem() + ".json");
      CHECK(fs::is_regular_file(out / r.plan_file));
      CHECK_THAT(r.reason, Catch::Contains("goal object"));
      CHECK(r.pnp == 0);
    }
  }
  for (const auto& [planner, n] : per_planner) CHECK(n == 2);

  // The tables are written, with nothing solved.
  CHECK(line_count(out / "table.csv") == 1 + 4);
  CHECK_THAT(read_text(out / "table.md"), Catch::Contains("8 runs, 2 failed, 2 timeout, 2 crashed, 2 invalid."));
}

TEST_CASE("isolation: out of memory is a crash with its peak memory recorded", "[benchmark]") {
#ifdef SEGMAN_SANITIZE
  // ASan reports diag-oom's out-of-memory, on purpose here: into the run's own log, not where a
  // CI collects the reports that must not happen (ASAN_OPTIONS=log_path=..., .ci/run).
  const char* options = std::getenv("ASAN_OPTIONS");
  const std::string to_stderr = std::string(options ? options : "") + ":log_path=stderr";
  setenv("ASAN_OPTIONS", to_stderr.c_str(), 1);
#endif
  TempDir tmp;
  const fs::path out = tmp / "run";
  const BenchResult result = run_bench({"--tasks", "corner", "--planner", "diag-oom,diag-fail",
                                        "--repeats", "1", "--jobs", "1", "--out", out.string()},
                                       tmp.path());
  INFO(result.err);
  REQUIRE(result.exit_code == 0);
  const auto records = read_runs_csv(out / "runs.csv").records;
  REQUIRE(records.size() == 2);
  CHECK(records[0].run.planner == "diag-oom");
  CHECK(records[0].status == RunStatus::Crashed);
  // diag-oom caps itself at +256 MiB of address space and touches what it gets.
  CHECK(records[0].peak_rss_mib > kIdleRunMiB);
  CHECK(records[0].peak_rss_mib < 1024.0);
  CHECK(records[1].status == RunStatus::Failed);
  CHECK(records[1].peak_rss_mib < kIdleRunMiB);
}

TEST_CASE("single run: one line and the exit code of the verdict", "[benchmark]") {
  TempDir tmp;
  const BenchResult failed =
      run_bench({"--scene", "corner", "--planner", "diag-fail", "--seed", "4"}, tmp.path());
  CHECK(failed.exit_code == 1);
  CHECK(failed.out == "corner seed=4 planner=diag-fail failed (diag-fail gives up on purpose) "
                      "time=0.000s\n");

  const fs::path plan = tmp / "plan.json";
  const BenchResult invalid = run_bench(
      {"--scene", "corner", "--planner", "diag-invalid", "--plan-out", plan.string()}, tmp.path());
  CHECK(invalid.exit_code == 1);
  CHECK_THAT(invalid.out, Catch::StartsWith("corner seed=1 planner=diag-invalid invalid (plan "
                                            "rejected by the validator: "));
  CHECK(fs::is_regular_file(plan));
  CHECK(line_count(tmp / "stdout.txt") == 1);
}
